"""Dispersion figures (thesis Figs. 7.2-7.4): landing points with ellipses, density, histograms, sensitivity,
optimization traces."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.ticker import MaxNLocator

from rocketsim_cli.plots.style import file_stem, finish, fit, fit_equal, new_figure, pick_unit, titled

OBJECTIVE_QUANTITY = {"maximize_apogee": ("apogee_m", "apogee"), "target_apogee": ("apogee_m", "apogee"),
                      "minimize_landing_distance": ("landing_distance_m", "landing distance")}


def figure_landing(east, north, statistics, name=""):
    from rocketsim_cli.dispersion.stats import ellipse_polygon

    ok = np.isfinite(east) & np.isfinite(north)
    polys = [ellipse_polygon(e) for e in statistics["landing"].get("ellipses", [])]
    all_e = np.concatenate([east[ok], [0.0]] + [p[:, 0] for p in polys])
    all_n = np.concatenate([north[ok], [0.0]] + [p[:, 1] for p in polys])
    unit, k = pick_unit(np.r_[all_e, all_n], "length")
    fig, ax = new_figure(figsize=(7.5, 7.5))
    ax.plot(east[ok] / k, north[ok] / k, ".", ms=2, alpha=0.5, color="C1", label=f"landing points ({ok.sum()})")
    for e, poly, color in zip(statistics["landing"].get("ellipses", []), polys, ("C0", "C2", "C3")):
        ax.plot(poly[:, 0] / k, poly[:, 1] / k, color=color, lw=1.5,
                label=f"{e['level'] * 100:.0f} % ellipse, {2 * e['semi_major_m'] / 1000:.2f} km major axis")
    ax.plot([0], [0], "k^", ms=8, label="launch site")
    fit_equal(ax, all_e / k, all_n / k, margin=0.06)
    ax.set_xlabel(f"east [{unit}]")
    ax.set_ylabel(f"north [{unit}]")
    ax.set_title(titled("landing dispersion", name))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best", framealpha=0.9)
    return fig


def figure_density(east, north, name=""):
    """Kernel density of the landing points, the axes exactly the density grid (no band without colour)."""
    from rocketsim_cli.dispersion.stats import landing_density

    ok = np.isfinite(east) & np.isfinite(north)
    ge, gn, dens = landing_density(east[ok], north[ok])
    unit, k = pick_unit(np.r_[ge, gn], "length")
    ratio = float(np.clip(np.ptp(ge) / np.ptp(gn), 0.5, 2.0))
    fig, ax = new_figure(figsize=(5.6 * ratio + 1.8, 6.2))
    cs = ax.contourf(ge / k, gn / k, dens * 1e6, levels=14, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="probability density [1/km²]")
    ax.plot([0], [0], "^", color="w", mec="k", ms=9, label="launch site")
    ax.set_xlim(ge[0] / k, ge[-1] / k)
    ax.set_ylim(gn[0] / k, gn[-1] / k)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(f"east [{unit}]")
    ax.set_ylabel(f"north [{unit}]")
    ax.set_title(titled("landing probability density", name), fontsize=10)
    ax.legend(fontsize=8, loc="upper left")
    return fig


def figure_histograms(apogee, distance, name=""):
    fig, axes = new_figure(1, 2, figsize=(11, 4.2))
    for ax, v, what in ((axes[0], apogee, "apogee"), (axes[1], distance, "landing distance")):
        v = v[np.isfinite(v)]
        unit, k = pick_unit(v, "length")
        v = v / k
        counts, edges, _ = ax.hist(v, bins=int(np.clip(len(v) // 8, 10, 40)), color="C0", alpha=0.8)
        ax.axvline(v.mean(), color="C3", label=f"mean {v.mean():.4g} {unit}")
        ax.axvspan(v.mean() - v.std(ddof=1), v.mean() + v.std(ddof=1), color="C3", alpha=0.1,
                   label=f"± 1 σ ({v.std(ddof=1):.3g} {unit})")
        fit(ax, edges, np.r_[0.0, counts], y_low=0.0)
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_xlabel(f"{what} [{unit}]")
        ax.set_ylabel("flights")
        ax.legend(fontsize=8, loc="upper right")
        ax.grid(alpha=0.3)
    fig.suptitle(titled("dispersion", name))
    return fig


def figure_sensitivity(shares: list[dict], key="share_landing_distance_m"):
    names = [s["parameter"] for s in shares]
    vals = [100 * s.get(key, 0.0) for s in shares]
    fig, ax = new_figure(figsize=(8, 0.4 * len(shares) + 2))
    ax.barh(names, vals, color="C0")
    ax.invert_yaxis()
    fit(ax, np.r_[0.0, vals], None, x_low=0.0)
    ax.set_xlabel(f"share of the variance of {key.removeprefix('share_').removesuffix('_m').replace('_', ' ')} [%]")
    ax.set_title("sensitivity")
    ax.grid(alpha=0.3, axis="x")
    return fig


def _parameter_label(p) -> str:
    return ".".join(p[0].split(".")[-2:]) + f" [{p[1] or 'config units'}]"


def _design_label(res, e) -> str:
    return ", ".join(f"{p[0].split('.')[-1]} {v:.4g}{' ' + p[1] if p[1] else ''}" for p, v in zip(res.parameters, e.x))


def _traces(ax, res):
    """Altitude against time of every design flown, the best one drawn over the others."""
    flown = [e for e in res.evaluations if e.series_t is not None]
    others = [e for e in flown if e is not res.best]
    unit, k = pick_unit(np.concatenate([e.series_z for e in flown] or [[0.0]]), "length")
    for n, e in enumerate(others):
        ax.plot(e.series_t, e.series_z / k, lw=0.9, color="0.6", label=None if n else f"other designs ({len(others)})")
    if any(e is res.best for e in flown):
        key, what = OBJECTIVE_QUANTITY.get(res.objective, ("apogee_m", "apogee"))
        value = getattr(res.best, key)
        v_unit, v_k = pick_unit([value], "length")
        ax.plot(res.best.series_t, res.best.series_z / k, lw=2.2, color="C3",
                label=f"best: {_design_label(res, res.best)} ({what} {value / v_k:.4g} {v_unit})")
    failed = sum(e.status != "ok" for e in res.evaluations)
    if failed:
        ax.plot([], [], " ", label=f"failed designs ({failed}): not flown, see (b)")
    if flown:
        fit(ax, np.concatenate([e.series_t for e in flown]), np.concatenate([e.series_z for e in flown]) / k,
            x_low=0.0, y_low=0.0)
        ax.legend(fontsize=8, loc="upper right")
    else:
        ax.text(0.5, 0.5, "no design flew", transform=ax.transAxes, ha="center", va="center")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"altitude [{unit}]")
    ax.grid(alpha=0.3)


def _design_space(ax, fig, res):
    """Each evaluation in the parameter space (or against its result, for one parameter) coloured by the
    objective's quantity; failed designs as red crosses, the best ringed by a star."""
    key, what = OBJECTIVE_QUANTITY.get(res.objective, ("apogee_m", "apogee"))
    ok = [e for e in res.evaluations if e.status == "ok"]
    bad = [e for e in res.evaluations if e.status != "ok"]
    two = len(res.parameters) >= 2
    vals = np.array([getattr(e, key) for e in ok])
    unit, k = pick_unit(vals, "length")

    def y_of(e):
        return e.x[1] if two else getattr(e, key) / k

    if ok:
        sc = ax.scatter([e.x[0] for e in ok], [y_of(e) for e in ok], c=vals / k, cmap="viridis", s=45,
                        edgecolors="k", lw=0.4, label=f"flown ({len(ok)})", zorder=2)
        if two:
            fig.colorbar(sc, ax=ax, label=f"{what} [{unit}]")
    if bad:  # with one parameter a failed design has no y: its cross sits on the bottom of the axes
        ax.scatter([e.x[0] for e in bad], [e.x[1] if two else 0.03 for e in bad], marker="X", s=70, color="C3",
                   label=f"failed ({len(bad)})", zorder=3, transform=ax.transData if two else ax.get_xaxis_transform())
    if res.best is not None:
        ax.scatter([res.best.x[0]], [y_of(res.best)], marker="*", s=320, facecolor="none", edgecolors="C3", lw=1.6,
                   label="best", zorder=4)
    fit(ax, [e.x[0] for e in res.evaluations], [e.x[1] for e in res.evaluations] if two else vals / k, margin=0.08)
    ax.set_xlabel(_parameter_label(res.parameters[0]))
    ax.set_ylabel(_parameter_label(res.parameters[1]) if two else f"{what} [{unit}]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3)


def figure_optimization(res, name=""):
    fig, axes = new_figure(1, 2, figsize=(13, 5.2), gridspec_kw={"width_ratios": (1.25, 1)})
    _traces(axes[0], res)
    axes[0].set_title("(a) altitude of each design", loc="left", fontsize=10)
    if res.evaluations:
        _design_space(axes[1], fig, res)
    axes[1].set_title("(b) designs tried", loc="left", fontsize=10)
    fig.suptitle(f"{titled('optimization', name)} ({res.objective.replace('_', ' ')}, "
                 f"{len(res.evaluations)} evaluations)")
    return fig


def plot_optimization(res, path, name=""):
    finish(figure_optimization(res, name), path, name)


DISPERSION_FIGURES = {"landing": figure_landing, "density": figure_density, "histograms": figure_histograms}


def plot_dispersion(east, north, apogee, distance, statistics, out_dir, name, fmt="png", only=None,
                    stem: str | None = None) -> list:
    """Write the dispersion figures as STEM-NAME.FORMAT (the stem from the run's name unless given)."""
    args = {"landing": (east, north, statistics, name), "density": (east, north, name),
            "histograms": (apogee, distance, name)}
    stem = stem or file_stem(name)
    written = []
    for key, make in DISPERSION_FIGURES.items():
        if only and key not in only:
            continue
        path = Path(out_dir) / f"{stem}-{key}.{fmt}"
        finish(make(*args[key]), path, name)
        written.append(path)
    return written
