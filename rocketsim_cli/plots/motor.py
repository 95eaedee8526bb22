"""Thrust curve figure (thesis Fig. 5.15)."""

from __future__ import annotations

from rocketsim_cli.plots.style import finish, new_figure


def plot_thrust_curve(entry, path):
    fig, ax = new_figure(figsize=(6, 4))
    d = entry.data
    ax.plot(d.time_s, d.thrust_n, "-o", ms=3, label=entry.label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("thrust [N]")
    ax.set_title(f"{entry.label}: {d.total_impulse_ns:.1f} N s, {d.burn_time_s:.2f} s")
    ax.grid(alpha=0.3)
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    finish(fig, path, entry.label)
