"""Dispersion figures (thesis Figs. 7.2-7.4): landing points with ellipses, density, histograms, sensitivity,
optimization traces."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rocketsim_cli.plots.style import finish, new_figure


def figure_landing(east, north, statistics, name=""):
    from rocketsim_cli.dispersion.stats import ellipse_polygon

    fig, ax = new_figure(figsize=(7, 7))
    ok = np.isfinite(east) & np.isfinite(north)
    ax.plot(east[ok], north[ok], ".", ms=2, alpha=0.5, color="C1", label=f"landing points ({ok.sum()})")
    for e, color in zip(statistics["landing"].get("ellipses", []), ("C0", "C2", "C3")):
        poly = ellipse_polygon(e)
        ax.plot(poly[:, 0], poly[:, 1], color=color, lw=1.5,
                label=f"{e['level'] * 100:.0f} % ellipse, {2 * e['semi_major_m'] / 1000:.2f} km major axis")
    ax.plot([0], [0], "k^", ms=8, label="launch site")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(f"landing dispersion {name}".strip())
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    return fig


def figure_density(east, north, name=""):
    from rocketsim_cli.dispersion.stats import landing_density

    ok = np.isfinite(east) & np.isfinite(north)
    ge, gn, dens = landing_density(east[ok], north[ok])
    fig, ax = new_figure(figsize=(7, 6))
    cs = ax.contourf(ge, gn, dens * 1e6, levels=14, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="probability density [1/km²]")
    ax.plot([0], [0], "^", color="w", mec="k", ms=9, label="launch site")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(f"landing probability density {name}".strip())
    ax.legend(fontsize=8)
    return fig


def figure_histograms(apogee, distance, name=""):
    fig, axes = new_figure(1, 2, figsize=(11, 4))
    for ax, v, label in ((axes[0], apogee, "apogee [m]"), (axes[1], distance, "landing distance [m]")):
        v = v[np.isfinite(v)]
        ax.hist(v, bins=40, color="C0", alpha=0.8)
        ax.axvline(v.mean(), color="C3", label=f"mean {v.mean():.0f}")
        ax.set_xlabel(label)
        ax.set_ylabel("flights")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle(f"dispersion {name}".strip())
    return fig


def figure_sensitivity(shares: list[dict], key="share_landing_distance_m"):
    fig, ax = new_figure(figsize=(8, 0.5 * len(shares) + 2))
    names = [s["parameter"] for s in shares]
    vals = [100 * s.get(key, 0.0) for s in shares]
    ax.barh(names, vals, color="C0")
    ax.set_xlabel(f"share of the variance of {key.removeprefix('share_')} [%]")
    ax.set_title("sensitivity")
    ax.grid(alpha=0.3, axis="x")
    return fig


def figure_optimization(res):
    fig, ax = new_figure(figsize=(8, 5))
    for e in res.evaluations:
        if e.series_t is None:
            continue
        label = ", ".join(f"{v:.4g}" for v in e.x)
        ax.plot(e.series_t, e.series_z / 1000, lw=1.2, label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("altitude [km]")
    ax.set_title("optimization: " + ", ".join(p[0].split(".")[-1] + f" [{p[1]}]" for p in res.parameters))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return fig


def plot_optimization(res, path, name=""):
    finish(figure_optimization(res), path, name)


def plot_dispersion(east, north, apogee, distance, statistics, out_dir, name, fmt="png", only=None) -> list:
    stem = name.replace(" ", "_").replace("/", "_").replace(",", "")
    figs = {"landing": lambda: figure_landing(east, north, statistics, name),
            "density": lambda: figure_density(east, north, name),
            "histograms": lambda: figure_histograms(apogee, distance, name)}
    written = []
    for key, make in figs.items():
        if only and key not in only:
            continue
        path = Path(out_dir) / f"{stem}-{key}.{fmt}"
        finish(make(), path, name)
        written.append(path)
    return written
