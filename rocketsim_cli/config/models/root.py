"""The whole configuration file."""

from __future__ import annotations

from rocketsim_cli.config.models.base import Field, Model
from rocketsim_cli.config.models.dispersion import Dispersion, Optimize
from rocketsim_cli.config.models.environment import Environment
from rocketsim_cli.config.models.expect import Expectation
from rocketsim_cli.config.models.rocket import Rocket
from rocketsim_cli.config.models.simulation import Simulation
from rocketsim_cli.config.models.site import Site


class Config(Model):
    """A flight: the rocket, where and in what weather it flies, and how to solve it."""

    name: str | None = Field(None, description="name of the case, shown in outputs")
    description: str | None = Field(None, description="free text")
    motors: list[str] = Field(default_factory=list, description="extra motor folders or files (relative paths)")
    rocket: Rocket = Field(description="the rocket, stage by stage")
    site: Site = Field(description="where it is launched from")
    environment: Environment = Field(default_factory=Environment, description="atmosphere, wind and gusts")
    simulation: Simulation = Field(default_factory=Simulation, description="solver and output options")
    dispersion: Dispersion | None = Field(None, description="Monte Carlo dispersion (`rocketsim dispersion`)")
    optimize: Optimize | None = Field(None, description="design optimization (`rocketsim optimize`)")
    expect: dict[str, Expectation | bool] = Field(
        default_factory=dict, description="metric -> expectation for `rocketsim check`; `complete: false` for a "
                                          "flight stopped on purpose (the default requires it to land)")
