"""Temperature, density and wind speed/direction against height (thesis Figs. 5.9-5.12)."""

from __future__ import annotations

import numpy as np

from rocketsim_cli.plots.style import density_axis, finish, fit, new_figure, pick_unit, titled


def figure_environment(records, label=""):
    h = np.array([r["altitude_m"] for r in records])
    unit, k = pick_unit(h, "length")
    h = h / k
    speed = np.array([r["wind_speed_mps"] for r in records])
    fig, axes = new_figure(1, 4, figsize=(13, 4.5), sharey=True)
    temperature = [r["temperature_k"] for r in records]
    axes[0].plot(temperature, h)
    fit(axes[0], temperature, h)
    axes[0].set_xlabel("temperature [K]")
    rho = [r["density_kgm3"] for r in records]
    axes[1].plot(rho, h)
    density_axis(axes[1], rho)
    axes[1].set_xlabel("density [kg/m³]")
    axes[2].plot(speed, h)
    fit(axes[2], speed, x_low=0.0)
    axes[2].set_xlabel("wind speed [m/s]")
    frm = np.array([r["wind_from_deg"] for r in records])
    axes[3].plot(np.where(speed > 1e-6, frm, np.nan), h, ".", ms=2)
    axes[3].set_xlabel("wind from [deg]")
    axes[3].set_xlim(0, 360)
    axes[3].set_xticks(range(0, 361, 90))
    axes[0].set_ylabel(f"height above site [{unit}]")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(titled("environment", label))
    return fig


def plot_environment(records, path, label=""):
    finish(figure_environment(records, label), path, label)
