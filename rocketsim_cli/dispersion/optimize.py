"""Design optimization (thesis section 7.3): fly the design at chosen points of the parameter space.

Every evaluation rebuilds the rocket (geometry changes mass, CM, CP and drag) and flies it.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from rocketsim_cli.errors import RocketsimError


@dataclass
class Evaluation:
    x: list[float]  # in the parameters' units
    apogee_m: float
    landing_distance_m: float
    objective: float
    status: str
    series_t: np.ndarray | None = None
    series_z: np.ndarray | None = None


@dataclass
class OptimizationResult:
    parameters: list  # (path, unit, low, high)
    evaluations: list[Evaluation] = field(default_factory=list)
    best: Evaluation | None = None
    objective: str = ""


def bounds_of(spec) -> list[tuple[str, str, float, float]]:
    """(path, unit, low, high) of each optimized parameter, in sorted path order."""
    from rocketsim_cli.dispersion.sampling import common_unit

    out = []
    for path in sorted(spec.parameters):
        b = spec.parameters[path]
        (lo, hi), unit = common_unit(path, [b.low, b.high], "optimize")
        out.append((path, unit, lo, hi))
    return out


def _format(unit, x):
    from rocketsim_cli.dispersion.sampling import Parameter

    return Parameter("", "uniform", (x, x), unit).format(x)


def optimize_design(doc, cfg, keep_series: bool = True, motors=()) -> OptimizationResult:
    """Evaluate designs within the bounds of ``cfg.optimize``; ``motors``: extra motor folders."""
    from rocketsim_cli.config.issues import validate
    from rocketsim_cli.config.loader import apply_overrides
    from rocketsim_cli.flight.build import build_flight_model
    from rocketsim_cli.flight.build_rocket import motor_library
    from rocketsim_cli.flight.solve import solve

    spec = cfg.optimize
    params = bounds_of(spec)
    target = None
    if spec.target is not None:
        from rocketsim_cli.units import to_si

        target = to_si(spec.target, "length")
    result = OptimizationResult(params, objective=spec.objective)
    seen: dict[tuple, float] = {}

    def evaluate(x):
        key = tuple(float(v) for v in x)
        if key in seen:  # optimizers come back to a design (Nelder-Mead at a bound): fly it once
            return seen[key]
        seen[key] = obj = fly_design(x)
        return obj

    def fly_design(x):
        overrides = [f"{path}={_format(unit, float(v))!r}" for (path, unit, _, _), v in zip(params, x)]
        try:
            c = validate(apply_overrides(doc, overrides + ["simulation.output_rate=10"], origin="design"))
            r = solve(build_flight_model(c, motor_library(c, list(motors))))
            apo = r.summary["apogee_m"] if r.summary["apogee_m"] is not None else math.nan
            dist = r.summary["landing_distance_m"] or math.nan
            status = "ok" if r.complete else r.status
        except RocketsimError as exc:
            apo, dist, status, r = math.nan, math.nan, f"{type(exc).__name__}: {str(exc).splitlines()[0]}", None
        if spec.objective == "maximize_apogee":
            obj = -apo
        elif spec.objective == "target_apogee":
            obj = abs(apo - target)
        else:
            obj = dist
        obj = obj if math.isfinite(obj) else 1e30
        ev = Evaluation([float(v) for v in x], apo, dist, obj, status)
        if keep_series and r is not None:
            ev.series_t, ev.series_z = r.series["time"], r.series["altitude"]
        result.evaluations.append(ev)
        return obj

    lows = np.array([p[2] for p in params])
    highs = np.array([p[3] for p in params])
    if spec.method == "grid":
        axes = [np.linspace(lo, hi, spec.points_per_parameter) for lo, hi in zip(lows, highs)]
        for x in itertools.product(*axes):
            evaluate(x)
    elif spec.method == "nelder-mead":
        from scipy.optimize import minimize

        minimize(evaluate, 0.5 * (lows + highs), method="Nelder-Mead", bounds=list(zip(lows, highs)),
                 options={"maxfev": spec.max_evaluations, "xatol": 1e-4 * float(np.max(highs - lows))})
    else:
        from scipy.optimize import differential_evolution

        popsize = 6
        maxiter = max(1, spec.max_evaluations // (popsize * len(params)) - 1)
        differential_evolution(evaluate, list(zip(lows, highs)), seed=spec.seed, popsize=popsize, maxiter=maxiter,
                               polish=False, tol=1e-6)
    ok = [e for e in result.evaluations if e.status == "ok"]
    result.best = min(ok, key=lambda e: e.objective) if ok else None
    return result
