"""A rigid body that is not built from rocket parts: mass properties and aerodynamic coefficients as given (the
vehicles of NASA's 6-DOF check-cases, a capsule, a payload with wind-tunnel data). Flown with attitude: 6dof."""

from __future__ import annotations

from pydantic import model_validator

from rocketsim_cli.config.models.base import Area, Field, Force, Inertia, Length, Mass, Model, Time

MAX_COEFFICIENT_POINTS = 2_000


class Inertias(Model):
    """Principal moments of inertia about the CM, in body axes: x forward (the roll axis), y right, z down."""

    xx: Inertia = Field(gt=0, description="roll inertia Ixx [kg m^2]")
    yy: Inertia = Field(gt=0, description="pitch inertia Iyy [kg m^2]")
    zz: Inertia = Field(gt=0, description="yaw inertia Izz [kg m^2]")


LinearMass = Mass | tuple[Mass, Mass]
LinearLength = Length | tuple[Length, Length]
LinearInertia = Inertia | tuple[Inertia, Inertia]
_LINEAR_SCHEMA_NOTE = "a value, or [at the start, at the end] of the phase, linear in time between"


class Phase(Model):
    """A span of the flight with constant thrust and mass properties linear in time (a burn at constant mass flow
    or a coast); the mass properties may jump between phases (a stage dropped)."""

    name: str | None = Field(None, description="label of the phase (its start is an event)")
    duration: Time | None = Field(None, gt=0, description="length of the phase [s]; the last one may leave it out "
                                                          "(it lasts to the end of the flight)")
    thrust: Force = Field(0.0, ge=0, description="constant thrust over the phase, along the body x axis through the "
                                                 "CM [N]")
    mass: LinearMass = Field(description=f"mass [kg]: {_LINEAR_SCHEMA_NOTE}")
    cm: LinearLength = Field(0.0, description=f"CM aft of the body's nose (its reference point) [m]: "
                                              f"{_LINEAR_SCHEMA_NOTE}")
    inertia: dict[str, LinearInertia] = Field(description=f"xx, yy, zz about the CM [kg m^2], each "
                                                          f"{_LINEAR_SCHEMA_NOTE}")
    moment_reference: Length | None = Field(None, description="point the aerodynamic moments are given about, aft "
                                                            "of the nose [m]; default: aero.moment_reference")

    @model_validator(mode="after")
    def _check(self):
        if set(self.inertia) != {"xx", "yy", "zz"}:
            raise ValueError(f"expected inertia with xx, yy and zz, found {sorted(self.inertia)}")
        values = [self.mass] + list(self.inertia.values())
        for v in values:
            for x in (v if isinstance(v, tuple) else (v,)):
                if not x > 0:
                    raise ValueError(f"expected masses and inertias above 0, found {x}")
        return self


Coefficient = float | list[tuple[float, float]]


class Aerodynamics(Model):
    """Force and moment coefficients of a rigid body (the NESC check-cases' DAVE-ML models): drag D = qbar S CD
    against the total angle of attack, lift CL and pitching moment Cm against alpha, side force CY and yawing
    moment Cn against beta (angles in degrees in the tables, linear between points, end values held), damping
    derivatives per radian of the non-dimensional rates p b/2V, q c/2V, r b/2V."""

    reference_area: Area = Field(gt=0, description="reference area S [m^2]")
    span: Length = Field(1.0, gt=0, description="lateral reference length b (roll and yaw) [m]")
    chord: Length = Field(1.0, gt=0, description="longitudinal reference length c (pitch) [m]")
    cd: Coefficient = Field(0.0, description="drag coefficient: a number or [[total angle of attack deg, CD], ...]")
    cl: Coefficient = Field(0.0, description="lift coefficient: a number or [[alpha deg, CL], ...]")
    cy: Coefficient = Field(0.0, description="side-force coefficient: a number or [[beta deg, CY], ...]")
    cm: Coefficient = Field(0.0, description="pitching-moment coefficient: a number or [[alpha deg, Cm], ...]")
    cn: Coefficient = Field(0.0, description="yawing-moment coefficient: a number or [[beta deg, Cn], ...]")
    clp: float = Field(0.0, description="roll damping derivative Clp [1/rad]")
    cmq: float = Field(0.0, description="pitch damping derivative Cmq [1/rad]")
    cnr: float = Field(0.0, description="yaw damping derivative Cnr [1/rad]")
    moment_reference: Length = Field(0.0, description="point the moments are given about, aft of the nose [m]")
    min_damping_speed: float = Field(0.1524, ge=0, description="lower limit of the air speed V in the damping "
                                                              "terms [m/s] (the DAVE-ML models': 0.5 ft/s)")

    @model_validator(mode="after")
    def _tables(self):
        for name in ("cd", "cl", "cy", "cm", "cn"):
            v = getattr(self, name)
            if isinstance(v, list):
                if not 1 <= len(v) <= MAX_COEFFICIENT_POINTS:
                    raise ValueError(f"{name}: expected 1 to {MAX_COEFFICIENT_POINTS} [angle deg, value] points, "
                                     f"found {len(v)}")
                angles = [a for a, _ in v]
                if any(b <= a for a, b in zip(angles, angles[1:])):
                    raise ValueError(f"{name}: expected increasing angles, found {angles}")
                if not all(-180.0 <= a <= 180.0 for a in angles):
                    raise ValueError(f"{name}: expected angles from -180 to 180 deg, found {angles}")
        return self


class RigidBody(Model):
    """A body given by its mass properties and aerodynamic coefficients (instead of a rocket of parts)."""

    name: str = Field("body", description="name shown in outputs")
    mass: Mass | None = Field(None, gt=0, description="mass [kg] (or phases)")
    inertia: Inertias | None = Field(None, description="principal inertias about the CM (or phases)")
    cm: Length = Field(0.0, description="CM aft of the body's nose (its reference point, as moment_reference) [m]")
    thrust: Force = Field(0.0, ge=0, description="thrust along the body x axis for the whole flight [N] (or phases, "
                                                 "for burns that end)")
    phases: list[Phase] | None = Field(None, min_length=1, max_length=100, description="burns and coasts in order, "
                                       "each with its thrust and mass properties, instead of mass, inertia, thrust")
    aero: Aerodynamics | None = Field(None, description="aerodynamic coefficients; default: none (a vacuum body)")

    @model_validator(mode="after")
    def _mass(self):
        if self.phases is None and (self.mass is None or self.inertia is None):
            raise ValueError("mass and inertia, or phases, found "
                             + ("neither" if self.mass is None and self.inertia is None else
                                "mass without inertia" if self.inertia is None else "inertia without mass"))
        if self.phases is not None and (self.mass is not None or self.inertia is not None or self.thrust):
            raise ValueError("phases, or mass, inertia and thrust, found both (each phase gives its own)")
        if self.phases is not None:
            for i, ph in enumerate(self.phases[:-1]):
                if ph.duration is None:
                    raise ValueError(f"a duration in phases[{i}] (only the last phase may leave it out), found none")
            last = self.phases[-1]
            if last.duration is None and any(isinstance(v, tuple) for v in [last.mass, last.cm,
                                                                               *last.inertia.values()]):
                raise ValueError(f"constant values in phases[{len(self.phases) - 1}], the last phase, which has no "
                                 "duration to change over, found a [start, end] pair (give it a duration, or add a "
                                 "constant phase after it)")
        return self
