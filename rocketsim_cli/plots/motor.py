"""Thrust curve figure (thesis Fig. 5.15)."""

from __future__ import annotations

import numpy as np

from rocketsim_cli.plots.style import finish, fit, new_figure, pick_unit


def figure_thrust_curve(entry):
    fig, ax = new_figure(figsize=(7, 4.5))
    d = entry.data
    unit, k = pick_unit(d.thrust_n, "force")
    thrust = np.asarray(d.thrust_n) / k
    ax.plot(d.time_s, thrust, "-o", ms=3)
    fit(ax, d.time_s, thrust, x_low=0.0, y_low=0.0)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"thrust [{unit}]")
    ax.set_title(f"{entry.label}: total impulse {d.total_impulse_ns:.1f} N s, burn time {d.burn_time_s:.2f} s")
    ax.grid(alpha=0.3)
    return fig


def plot_thrust_curve(entry, path):
    finish(figure_thrust_curve(entry), path, entry.label)
