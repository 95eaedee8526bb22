"""Temperature, density and wind speed/direction against height (thesis Figs. 5.9-5.12)."""

from __future__ import annotations

import numpy as np

from rocketsim_cli.plots.style import finish, new_figure


def plot_environment(records, path, label=""):
    h = np.array([r["altitude_m"] for r in records])
    km = h.max() > 5000
    h = h / 1000 if km else h
    fig, axes = new_figure(1, 4, figsize=(13, 4.5), sharey=True)
    axes[0].plot([r["temperature_k"] for r in records], h)
    axes[0].set_xlabel("temperature [K]")
    axes[1].semilogx([r["density_kgm3"] for r in records], h)
    axes[1].set_xlabel("density [kg/m³]")
    axes[2].plot([r["wind_speed_mps"] for r in records], h)
    axes[2].set_xlabel("wind speed [m/s]")
    axes[3].plot([r["wind_from_deg"] for r in records], h, ".", ms=2)
    axes[3].set_xlabel("wind from [deg]")
    axes[3].set_xlim(0, 360)
    axes[0].set_ylabel(f"height above site [{'km' if km else 'm'}]")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"environment {label}".strip())
    finish(fig, path, label)
