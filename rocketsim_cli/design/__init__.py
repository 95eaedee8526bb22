"""Rocket design: components -> mass, CM, inertia, Barrowman CP/CNa and drag (thesis chapter 4, section 5.2)."""
