"""Atmosphere, wind and the Earth. Knows nothing of files' formats beyond pure parsers, or of screens."""
