"""How well a dispersion knows its answer: bootstrap confidence intervals of the 95 % landing ellipse's
semi-axes, Wilson's score interval of the probability of landing outside the recovery area, and the runs a stated
precision needs.

The bootstrap draws its resamples from a generator seeded with the dispersion's master seed, so the intervals
are the same bit for bit for the same samples. Precision is the interval's half-width relative to the estimate
(for a probability p, relative to max(p, 1 %): a probability of 0 is known to the resolution of the runs)."""

from __future__ import annotations

import math

import numpy as np

from rocketsim_cli.dispersion import stats

LEVEL = 0.95  # the ellipse whose axes are watched
N_BOOT = 400
P_FLOOR = 0.01


def _metrics(e, n, area: dict | None) -> dict:
    mean = np.array([e.mean(), n.mean()])
    ell = stats.ellipse(mean, np.cov(np.vstack([e, n])), LEVEL)
    out = {"ellipse95_semi_major_m": ell["semi_major_m"], "ellipse95_semi_minor_m": ell["semi_minor_m"]}
    if area is not None:
        poly = np.array(area["polygon_en"]) if "polygon_en" in area else None
        out["outside_recovery_area"] = stats.outside_probability(e, n, area.get("radius_m"), poly)
    return out


def intervals(east, north, area: dict | None, seed: int, confidence: float = 0.95) -> dict:
    """metric -> {estimate, low, high, relative_half_width} from a seeded percentile bootstrap."""
    ok = np.isfinite(east) & np.isfinite(north)
    e, n = np.asarray(east)[ok], np.asarray(north)[ok]
    if len(e) < 10:
        return {}
    est = _metrics(e, n, area)
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(2**31 - 1,)))
    boot = {k: np.empty(N_BOOT) for k in est}
    for b in range(N_BOOT):
        idx = rng.integers(0, len(e), len(e))
        for k, v in _metrics(e[idx], n[idx], area).items():
            boot[k][b] = v
    a = (1.0 - confidence) / 2.0
    out = {}
    for k, v in est.items():
        lo, hi = (float(x) for x in np.quantile(boot[k], [a, 1.0 - a]))
        if k == "outside_recovery_area":
            lo, hi = wilson(v, len(e), confidence)
        scale = max(v, P_FLOOR) if k == "outside_recovery_area" else abs(v)
        out[k] = {"estimate": float(v), "low": lo, "high": hi, "confidence": confidence,
                  "relative_half_width": (hi - lo) / 2.0 / scale if scale > 0 else math.inf}
    return out


def wilson(p: float, n: int, confidence: float) -> tuple[float, float]:
    """Wilson's score interval of a binomial proportion p of n: a bootstrap of p = 0 (no landing outside) is
    [0, 0] whatever n, as if certain; Wilson's upper end is about z^2 / n then (0.26 % after 1,500 runs at 95 %)."""
    from statistics import NormalDist

    z = NormalDist().inv_cdf(0.5 + confidence / 2.0)
    z2n = z * z / n
    centre = (p + z2n / 2.0) / (1.0 + z2n)
    half = z / (1.0 + z2n) * math.sqrt(p * (1.0 - p) / n + z2n / (4.0 * n))
    return (0.0 if p == 0.0 else max(0.0, centre - half)), (1.0 if p == 1.0 else min(1.0, centre + half))


def runs_needed(runs: int, ci: dict, precision: float) -> int:
    """The runs at which every interval should reach ``precision`` (a half-width falls as 1/sqrt(runs))."""
    worst = max((c["relative_half_width"] for c in ci.values()), default=math.inf)
    if not math.isfinite(worst):
        return 2 * runs
    return max(runs, int(math.ceil(runs * (worst / precision) ** 2)))
