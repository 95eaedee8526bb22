"""The rocket's properties over time with its stage events (thesis Fig. 6.1)."""

from __future__ import annotations

import numpy as np

from rocketsim_cli.plots.style import finish, new_figure


def property_series(asm, t_end: float | None = None):
    """Concatenate the segment tables (the last segment is held for one second past the last event)."""
    parts = {k: [] for k in ("t", "thrust", "mass", "cm", "cp", "inertia", "aref")}
    for seg in asm.segments:
        t = seg.time_s
        parts["t"].append(t)
        parts["thrust"].append(seg.thrust)
        parts["mass"].append(seg.mass)
        parts["cm"].append(seg.cm)
        parts["cp"].append(seg.cp)
        parts["inertia"].append(seg.inertia)
        parts["aref"].append(seg.reference_area)
    return {k: np.concatenate(v) for k, v in parts.items()}


def plot_properties(asm, path, label=""):
    s = property_series(asm)
    fig, axes = new_figure(3, 2, figsize=(11, 9), sharex=True)
    panels = [("thrust", 1.0, "thrust [N]", "(a) thrust"), ("mass", 1000.0, "mass [g]", "(b) mass"),
              ("cm", 100.0, "CM from the nose tip [cm]", "(c) centre of mass"),
              ("cp", 100.0, "CP from the nose tip [cm]", "(d) centre of pressure"),
              ("inertia", 1000.0, "transverse inertia [g m²]", "(e) inertia about the CM"),
              ("aref", 1e4, "reference area [cm²]", "(f) reference area")]
    for ax, (key, scale, ylabel, title) in zip(axes.flat, panels):
        ax.plot(s["t"], s[key] * scale, lw=1.5, label=ylabel.split(" [")[0])
        for e in asm.events:
            ax.axvline(e.time_s, color="0.6", lw=0.7, ls=":")
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
    axes[1, 0].plot(s["t"], s["cp"] * 100, lw=1, ls="--", color="C3", label="CP")
    axes[1, 0].legend(fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("time after ignition [s]")
    fig.suptitle(f"rocket properties over time: {label}")
    finish(fig, path, label)
