"""Pydantic models of the configuration files (frozen, extra keys forbidden, SI floats)."""

from rocketsim_cli.config.models.root import Config

__all__ = ["Config"]
