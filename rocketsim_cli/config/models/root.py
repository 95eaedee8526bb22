"""The whole configuration file."""

from __future__ import annotations

from pydantic import model_validator

from rocketsim_cli.config.models.base import Field, Model
from rocketsim_cli.config.models.body import RigidBody
from rocketsim_cli.config.models.dispersion import Dispersion, Optimize
from rocketsim_cli.config.models.environment import Environment
from rocketsim_cli.config.models.expect import Expectation
from rocketsim_cli.config.models.rocket import Rocket
from rocketsim_cli.config.models.simulation import Simulation
from rocketsim_cli.config.models.site import Site
from rocketsim_cli.config.models.start import Start


class Config(Model):
    """A flight: the rocket, where and in what weather it flies, and how to solve it."""

    name: str | None = Field(None, description="name of the case, shown in outputs")
    description: str | None = Field(None, description="free text")
    motors: list[str] = Field(default_factory=list, description="extra motor folders or files (relative paths)")
    rocket: Rocket | None = Field(None, description="the rocket, stage by stage (or a body)")
    body: RigidBody | None = Field(None, description="instead of a rocket: a rigid body of given mass properties "
                                                     "and aerodynamic coefficients (attitude: 6dof, with start)")
    site: Site = Field(description="where it is launched from (with start: the ground and the origin of the "
                                   "east/north/up outputs)")
    start: Start | None = Field(None, description="attitude 6dof: fly from this state instead of the rail")
    environment: Environment = Field(default_factory=Environment, description="atmosphere, wind and gusts")
    simulation: Simulation = Field(default_factory=Simulation, description="solver and output options")
    dispersion: Dispersion | None = Field(None, description="Monte Carlo dispersion (`rocketsim dispersion`)")
    optimize: Optimize | None = Field(None, description="design optimization (`rocketsim optimize`)")
    expect: dict[str, Expectation | bool] = Field(
        default_factory=dict, description="metric -> expectation for `rocketsim check`; `complete: false` for a "
                                          "flight stopped on purpose (the default requires it to land)")

    @model_validator(mode="after")
    def _vehicle(self):
        if (self.rocket is None) == (self.body is None):
            raise ValueError("expected rocket or body (exactly one of them)")
        if self.body is not None and self.simulation.attitude != "6dof":
            raise ValueError(f"simulation.attitude: 6dof with a body, found {self.simulation.attitude}")
        if self.body is not None and self.start is None:
            raise ValueError("a start: state with a body (it has no rail to start from), found none")
        if self.start is not None and self.rocket is not None:
            raise ValueError("start: with a body only, found it with a rocket (a rocket starts on its rail)")
        if self.body is not None and (self.dispersion is not None or self.optimize is not None):
            raise ValueError("no dispersion: or optimize: section with a body (they vary rockets), found one")
        return self
