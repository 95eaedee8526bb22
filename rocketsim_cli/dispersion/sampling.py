"""Draws per sample from (master seed, sample index): the same samples whatever the executor or worker count.

Each sample has its own generator, ``SeedSequence(seed, spawn_key=(index,))``; parameters are drawn in
sorted path order. A value keeps the unit of its distribution's parameters: N("4.3 m/s", "1 m/s") draws
"5.02 m/s", which the config's validator converts like any value written in a file.
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass

import numpy as np

from rocketsim_cli.errors import ConfigError, ConfigIssue

def split_quantity(value) -> tuple[float, str]:
    """'4.3 m/s' -> (4.3, 'm/s'); 4.3 -> (4.3, '')."""
    from rocketsim_cli.units import split_number_unit

    return split_number_unit(value)


def common_unit(path: str, values: list, section: str = "dispersion") -> tuple[list[float], str]:
    try:
        nums, units = zip(*(split_quantity(v) for v in values))
    except ValueError:
        raise ConfigError([ConfigIssue(section, None, None, f"{section}.parameters.{path}",
                                       "numbers, or numbers with units", ", ".join(map(repr, values)))]) from None
    given = {u for u in units if u}
    if len(given) > 1:
        from rocketsim_cli.units import registry

        ureg = registry()
        base = next(u for u in units if u)
        try:
            nums = [n if not u else ureg.Quantity(n, u).to(base).magnitude for n, u in zip(nums, units)]
        except Exception:
            raise ConfigError([ConfigIssue(section, None, None, f"{section}.parameters.{path}",
                                           "parameters in one unit or compatible units", ", ".join(given))]) from None
        return [float(n) for n in nums], base
    return list(nums), (given.pop() if given else "")


@dataclass(frozen=True)
class Parameter:
    path: str
    kind: str
    args: tuple  # numbers in `unit`
    unit: str

    def draw(self, rng: np.random.Generator) -> float:
        a = self.args
        if self.kind == "normal":
            return float(rng.normal(a[0], a[1]))
        if self.kind == "truncnormal":
            mean, std, lo, hi = a
            for _ in range(10000):
                x = rng.normal(mean, std)
                if lo <= x <= hi:
                    return float(x)
            return float(np.clip(mean, lo, hi))
        if self.kind == "uniform":
            return float(rng.uniform(a[0], a[1]))
        if self.kind == "triangular":
            return float(rng.triangular(a[0], a[1], a[2]))
        if self.kind in ("choice", "values"):
            return float(a[int(rng.integers(len(a)))])
        raise ValueError(self.kind)

    @property
    def mean(self) -> float:
        a = self.args
        if self.kind in ("normal", "truncnormal"):
            return float(a[0])
        if self.kind == "uniform":
            return 0.5 * (a[0] + a[1])
        if self.kind == "triangular":
            return (a[0] + a[1] + a[2]) / 3.0
        return float(np.mean(a))

    def format(self, x: float):
        """The value for the config: a plain number in the config's convention (SI, angles in degrees)."""
        if not self.unit:
            return float(x)
        a, b, angle = _affine(self.unit)
        return a * x + b if not angle else math.degrees(a * x + b)


@functools.lru_cache(maxsize=256)
def _affine(unit: str) -> tuple[float, float, bool]:
    """SI value = a x + b for a number x in ``unit`` (b for offset units such as degC); angles in radians."""
    from rocketsim_cli.units import registry

    ureg = registry()
    q1 = ureg.Quantity(1.0, unit)
    angle = q1.dimensionless and q1.to_base_units().magnitude != 1.0 or unit in ("deg", "degree", "degrees", "rad")
    if angle:
        return float(q1.to("radian").magnitude), 0.0, True
    base0 = ureg.Quantity(0.0, unit).to_base_units().magnitude
    base1 = q1.to_base_units().magnitude
    return float(base1 - base0), float(base0), False


def parameters_of(spec) -> list[Parameter]:
    """The distributions of a dispersion section, in sorted path order; ConfigError with every bad one."""
    params, issues = parameters_and_issues(spec)
    if issues:
        raise ConfigError(issues)
    return params


def parameters_and_issues(spec) -> tuple[list[Parameter], list[ConfigIssue]]:
    out, issues = [], []
    for path in sorted(spec.parameters):
        d = spec.parameters[path]
        if d.distribution == "normal":
            raw = [d.mean, d.std]
        elif d.distribution == "truncnormal":
            raw = [d.mean, d.std, d.low, d.high]
        elif d.distribution == "uniform":
            raw = [d.low, d.high]
        elif d.distribution == "triangular":
            raw = [d.low, d.mode, d.high]
        else:
            raw = list(d.values)
        try:
            nums, unit = common_unit(path, raw)
        except ConfigError as exc:
            issues += exc.issues
            continue
        out.append(Parameter(path, d.distribution, tuple(nums), unit))
    return out, issues


def sample_values(params: list[Parameter], seed: int, index: int) -> list[float]:
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(index,)))
    return [p.draw(rng) for p in params]


def factorial_values(params: list[Parameter]) -> list[list[float]]:
    """Every combination of the parameters' value lists (thesis eq. 7.1: N = prod N_i)."""
    for p in params:
        if p.kind not in ("values", "choice"):
            raise ConfigError([ConfigIssue("dispersion", None, None, f"dispersion.parameters.{p.path}",
                                           "a list of values (distribution: values) in factorial mode", p.kind)])
    return [list(c) for c in itertools.product(*(p.args for p in params))]


def overrides_for(params: list[Parameter], values: list[float]) -> list[str]:
    """`--set`-style overrides for one sample."""
    return [f"{p.path}={float(p.format(float(x)))!r}" for p, x in zip(params, values)]


def check_parameters(doc, candidates: dict, section: str) -> None:
    """Each varied path and its unit against the config, before anything flies: the config with the parameter
    at each of ``candidates[path]`` (numbers with their unit) must validate. Problems point at the parameter's
    line in the ``dispersion:`` or ``optimize:`` section; problems of the config itself are left to its own
    validation."""
    from rocketsim_cli.config.issues import validate
    from rocketsim_cli.config.loader import apply_overrides

    issues = []
    for path, values in candidates.items():
        file, line, col = doc.locate((section, "parameters", path))
        for value in values if isinstance(values, list) else [values]:
            try:
                validate(apply_overrides(doc, {path: value}, origin=section))
            except ConfigError as exc:
                mine = [i for i in exc.issues if i.file == section]
                issues += [ConfigIssue(file, line, col, f"{section}.parameters.{path}", i.expected,
                                       f"{i.found} (as {i.path})" if i.path != path else i.found, i.suggestion)
                           for i in mine]
                if mine:
                    break  # one problem per parameter
    issues += _masked_masses(doc, candidates, section)
    if issues:
        raise ConfigError(issues)


NORMAL_REACH_STD = 4.0  # a normal's draws are looked at this far from its mean (3e-5 of them lie beyond)


def normal_reach(doc, params: list[Parameter], section: str = "dispersion") -> list[str]:
    """Warnings for the normal distributions whose draws cross what the config accepts (a wind speed below 0):
    such samples fail, and the statistics are of the others. The bound is found by bisection between the mean
    (valid: check_parameters saw to it) and NORMAL_REACH_STD standard deviations out; the share beyond it is the
    normal's tail there."""
    from statistics import NormalDist

    from rocketsim_cli.config.issues import validate
    from rocketsim_cli.config.loader import apply_overrides

    def valid(p, x):
        try:
            validate(apply_overrides(doc, {p.path: f"{x!r} {p.unit}" if p.unit else x}, origin=section))
        except ConfigError:
            return False
        return True

    out = []
    for p in params:
        if p.kind != "normal" or not p.args[1] > 0:
            continue
        mean, std = float(p.args[0]), float(p.args[1])
        unit = f" {p.unit}" if p.unit else ""
        for sign in (-1.0, 1.0):
            lo, hi = mean, mean + sign * NORMAL_REACH_STD * std
            if valid(p, hi) or not valid(p, lo):
                continue
            for _ in range(24):
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if valid(p, mid) else (lo, mid)
            share = 1.0 - NormalDist().cdf(abs(hi - mean) / std)
            edge = lo if abs(lo) > 1e-5 * std else 0.0  # the last value accepted, to the bisection's resolution
            out.append(f"{section}.parameters.{p.path}: a normal of mean {mean:g}{unit} and std {std:g}{unit} draws "
                       f"{'below' if sign < 0 else 'above'} {edge:.4g}{unit}, which the config refuses, in about "
                       f"{share * 100:.2g} % of the samples; those fail and the statistics are of the others (a "
                       f"truncnormal with {'low' if sign < 0 else 'high'}: keeps every draw inside)")
    return out


def _masked_masses(doc, candidates: dict, section: str) -> list:
    """A part's mass varied under its stage's measured mass varies nothing (the override replaces it)."""
    import re

    from rocketsim_cli.config.issues import validate

    masked = [(p, int(m.group(1))) for p in candidates
              if (m := re.match(r"rocket\.stages\[(\d+)\]\.(nose|body|boattail|connector)\.mass$", p))]
    if not masked:
        return []
    try:
        stages = validate(doc).rocket.stages
    except ConfigError:
        return []  # the config's own problems are its validation's
    out = []
    for path, k in masked:
        ov = stages[k].override if k < len(stages) else None
        if ov is not None and ov.mass is not None:
            file, line, col = doc.locate((section, "parameters", path))
            out.append(ConfigIssue(file, line, col, f"{section}.parameters.{path}",
                                   f"a mass the stage's override does not replace (vary rocket.stages[{k}]."
                                   "override.mass)", f"rocket.stages[{k}].override.mass is set: this one has no effect"))
    return out


def central_values(params: list[Parameter]) -> dict:
    """The values of each parameter that must all be valid, as numbers with their unit (what the config would
    be given): every value of a choice, both ends of a bounded distribution, the mean of a normal one."""
    out = {}
    for p in params:
        a = p.args
        if p.kind in ("choice", "values"):
            xs = list(a)
        elif p.kind == "uniform":
            xs = [a[0], a[1]]
        elif p.kind == "triangular":
            xs = [a[0], a[1], a[2]]
        elif p.kind == "truncnormal":
            xs = [a[0], max(a[2], a[0] - 3 * a[1]), min(a[3], a[0] + 3 * a[1])]
        else:
            xs = [p.mean]
        out[p.path] = [f"{x!r} {p.unit}" if p.unit else x for x in xs]
    return out


def located(exc: ConfigError, doc, section: str) -> ConfigError:
    """The issues of a section's parameters placed at their lines in the file."""
    out = []
    for i in exc.issues:
        if i.file == section and i.path.startswith(f"{section}.parameters."):
            file, line, col = doc.locate((section, "parameters", i.path.removeprefix(f"{section}.parameters.")))
            out.append(ConfigIssue(file, line, col, i.path, i.expected, i.found, i.suggestion))
        else:
            out.append(i)
    return ConfigError(out)
