"""Atmosphere models: each gives temperature and pressure at geometric altitudes; the rest follows."""
