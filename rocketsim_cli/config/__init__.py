"""Configuration files -> validated Config. Knows no physics."""
