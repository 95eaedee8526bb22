"""Which input matters: one parameter at a time (thesis Table 7.3) and variance shares from a full run.

One at a time: each parameter is drawn from its distribution with the others held at their means; the
landing point's mean and standard deviation are reported per parameter. Variance shares: the landing
east and north coordinates of a full Monte Carlo run are regressed linearly on the standardized drawn
parameters; the squared standardized coefficients, scaled to sum to the regression's R^2, are the
first-order shares of a linear model (the rest, 1 - R^2, is interaction and non-linearity).
"""

from __future__ import annotations

import copy

import numpy as np

from rocketsim_cli.config.loader import RawDocument, set_path, parse_set_path
from rocketsim_cli.dispersion.batch import run_dispersion


def _doc_with(doc, fixed: dict, keep: str, spec_data: dict):
    data = copy.deepcopy(doc.data)
    for path, value in fixed.items():
        set_path(data, parse_set_path(path), value)
    data["dispersion"] = dict(spec_data, parameters={keep: spec_data["parameters"][keep]},
                              runs=spec_data.get("one_at_a_time_samples", 20))
    return RawDocument(data, doc.source, doc.path)


def one_at_a_time(doc, cfg, executor="processes", workers=None, progress=None, motors=()) -> list[dict]:
    from rocketsim_cli.config.issues import validate
    from rocketsim_cli.dispersion.sampling import parameters_of

    params = parameters_of(cfg.dispersion)
    means = {p.path: p.format(p.mean) for p in params}
    spec_data = copy.deepcopy(doc.data["dispersion"])
    rows = []
    for k, p in enumerate(params):
        fixed = {q: v for q, v in means.items() if q != p.path}
        d = _doc_with(doc, fixed, p.path, spec_data)
        c = validate(d)
        r = run_dispersion(d, c, executor=executor, workers=workers, chunk=5, motors=motors)
        e, n = r.column("landing_east_m"), r.column("landing_north_m")
        ok = np.isfinite(e)
        rows.append({"parameter": p.path, "distribution": f"{p.kind}{tuple(round(a, 6) for a in p.args)} {p.unit}",
                     "samples": int(ok.sum()), "mean_east_m": float(e[ok].mean()), "mean_north_m": float(n[ok].mean()),
                     "std_east_m": float(e[ok].std(ddof=1)), "std_north_m": float(n[ok].std(ddof=1))})
        if progress:
            progress(k + 1, len(params))
    return rows


def variance_shares(result) -> list[dict]:
    x = result.drawn
    out = []
    ok = np.isfinite(result.column("landing_east_m"))
    xs = x[ok]
    sd = xs.std(axis=0, ddof=1)
    z = (xs - xs.mean(axis=0)) / np.where(sd > 0, sd, 1.0)
    shares = {}
    for name in ("landing_east_m", "landing_north_m", "landing_distance_m", "apogee_m"):
        y = result.column(name)[ok]
        if y.std() == 0:
            continue
        yz = (y - y.mean()) / y.std(ddof=1)
        beta, *_ = np.linalg.lstsq(z, yz, rcond=None)
        # the squared standardized coefficients sum to R^2 only for uncorrelated draws; a finite sample's
        # correlations can push one past 100 %: scale them to sum to the regression's R^2
        resid = yz - z @ beta
        r2 = max(0.0, 1.0 - float(resid @ resid) / float(yz @ yz))
        b2 = beta**2
        shares[name] = b2 * (r2 / b2.sum()) if b2.sum() > 0 else b2
    for j, p in enumerate(result.parameters):
        out.append({"parameter": p.path, **{f"share_{k}": float(v[j]) for k, v in shares.items()}})
    return out
