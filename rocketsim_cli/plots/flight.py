"""Flight figures from a FlightResult (thesis Figs. 6.1, 6.3, 6.4, 6.7): each `figure_*` returns the figure."""

from __future__ import annotations

import numpy as np

from rocketsim_cli.plots.style import finish, new_figure

G0 = 9.80665
EVENT_KINDS_SHOWN = ("rail_exit", "burnout", "ignition", "apogee", "deployment", "drop_body", "drop_connector",
                     "drop_boosters", "landing")


def _event_points(result):
    """Events to mark, those at the same time merged into one label."""
    s = result.series
    groups: list[list] = []
    for e in result.events:
        if e.kind not in EVENT_KINDS_SHOWN:
            continue
        if groups and abs(groups[-1][0].time_s - e.time_s) < 1e-6:
            groups[-1].append(e)
        else:
            groups.append([e])
    pts = []
    for g in groups:
        i = int(np.clip(np.searchsorted(s["time"], g[0].time_s), 0, len(s["time"]) - 1))
        pts.append((" / ".join(e.name for e in g), s["east"][i], s["north"][i], s["altitude"][i]))
    return pts


def _mark_events(ax, result, ymin=None):
    for e in result.events:
        if e.kind in ("burnout", "ignition", "apogee", "deployment", "drop_body", "drop_connector", "drop_boosters"):
            ax.axvline(e.time_s, color="0.7", lw=0.6, ls=":")


def figure_trajectory_3d(result):
    import matplotlib.pyplot as plt

    s = result.series
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    ax.plot(s["east"], s["north"], s["altitude"], lw=1.5, label="trajectory")
    ax.scatter([0], [0], [0], color="k", marker="^", s=40, label="launch site")
    for label, x, y, z in _event_points(result):
        ax.scatter([x], [y], [z], s=18)
        ax.text(x, y, z, f"  {label}", fontsize=7)
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_zlabel("altitude [m]")
    ax.set_title(f"trajectory: {result.name}")
    ax.legend(loc="upper left", fontsize=8)
    return fig


def ground_track_distance(s):
    """Horizontal distance along the line from the pad to the landing point (signed)."""
    e, n = s["east"], s["north"]
    d = np.array([e[-1], n[-1]])
    norm = np.hypot(*d)
    u = d / norm if norm > 0 else np.array([1.0, 0.0])
    return e * u[0] + n * u[1]


def figure_profile(result):
    s = result.series
    fig, ax = new_figure(figsize=(7, 4.5))
    ax.plot(ground_track_distance(s), s["altitude"], lw=1.5, label=result.name)
    ax.plot([0], [0], "k^", label="launch site")
    ax.set_xlabel("ground track towards the landing point [m]")
    ax.set_ylabel("altitude [m]")
    ax.set_title("trajectory profile")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def figure_ground_track(result):
    s = result.series
    fig, ax = new_figure(figsize=(6, 6))
    ax.plot(s["east"], s["north"], lw=1.5, label="ground track")
    ax.plot([0], [0], "k^", label="launch site")
    ax.plot([s["east"][-1]], [s["north"][-1]], "rx", ms=9, label="landing")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title("ground track")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def figure_flight_data(result):
    """Fig. 6.4: altitude, vertical velocity, longitudinal acceleration, Mach, alpha, flight path, CD."""
    s = result.series
    t = s["time"]
    apogee_t = result.summary.get("apogee_time_s") or t[-1]
    up = t <= apogee_t * 1.05
    # CD only where it means something: the rocket's own, at more than 5 m/s air speed, before any canopy
    deploy = next((e.time_s for e in result.events if e.kind == "deployment"), np.inf)
    cd_ok = (s["air_speed"] > 5.0) & (t < deploy) & up
    fpa = np.where(s["speed"] > 0.5, s["flight_path_angle"], np.nan)
    fig, axes = new_figure(4, 2, figsize=(11, 12))
    panels = [
        (t, s["altitude"], "altitude [m]", "(a) altitude"),
        (t[up], s["velocity_up"][up], "vertical velocity [m/s]", "(b) vertical velocity"),
        (t[up], s["longitudinal_acceleration"][up] / G0, "longitudinal acceleration [g]", "(c) acceleration"),
        (t[up], s["mach"][up], "Mach number", "(d) Mach"),
        (t[up], s["angle_of_attack"][up], "angle of attack [deg]", "(e) angle of attack"),
        (t, fpa, "flight path angle [deg]", "(f) flight path angle"),
        (t[cd_ok], s["cd"][cd_ok], "drag coefficient", "(g) CD until apogee"),
        (t[up], s["dynamic_pressure"][up] / 1000, "dynamic pressure [kPa]", "(h) dynamic pressure"),
    ]
    for ax, (x, y, ylabel, title) in zip(axes.flat, panels):
        ax.plot(x, y, lw=1.2)
        _mark_events(ax, result)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
    fig.suptitle(f"flight data: {result.name}")
    return fig


def figure_properties(result):
    """Fig. 6.1 from the stored series: thrust, mass, CM and CP, inertia, reference area, static margin."""
    s = result.series
    t = s["time"]
    burn = t <= (result.summary.get("apogee_time_s") or t[-1])
    fig, axes = new_figure(3, 2, figsize=(11, 9))
    axes[0, 0].plot(t[burn], s["thrust"][burn])
    axes[0, 0].set_ylabel("thrust [N]")
    axes[0, 1].plot(t[burn], s["mass"][burn] * 1000)
    axes[0, 1].set_ylabel("mass [g]")
    axes[1, 0].plot(t[burn], s["cm"][burn] * 100, label="CM")
    axes[1, 0].plot(t[burn], s["cp"][burn] * 100, "--", label="CP")
    axes[1, 0].set_ylabel("from the nose tip [cm]")
    axes[1, 0].legend(fontsize=8)
    axes[1, 1].plot(t[burn], s["inertia"][burn] * 1000)
    axes[1, 1].set_ylabel("transverse inertia [g m²]")
    axes[2, 0].plot(t[burn], s["reference_area"][burn] * 1e4)
    axes[2, 0].set_ylabel("reference area [cm²]")
    axes[2, 1].plot(t[burn], s["static_margin"][burn])
    axes[2, 1].set_ylabel("static margin [cal]")
    for ax in axes.flat:
        _mark_events(ax, result)
        ax.grid(alpha=0.3)
        ax.set_xlabel("time [s]")
    fig.suptitle(f"rocket properties: {result.name}")
    return fig


def figure_environment(result):
    """The air the rocket flew through: density and wind against altitude (Figs. 5.9-5.12 along the path)."""
    s = result.series
    order = np.argsort(s["altitude"])
    z = s["altitude"][order]
    fig, axes = new_figure(1, 3, figsize=(11, 4.5))
    axes[0].semilogx(s["air_density"][order], z)
    axes[0].set_xlabel("air density [kg/m³]")
    speed = np.hypot(s["wind_east"], s["wind_north"])[order]
    axes[1].plot(speed, z)
    axes[1].set_xlabel("wind speed [m/s]")
    frm = (np.degrees(np.arctan2(-s["wind_east"], -s["wind_north"])) % 360)[order]
    axes[2].plot(np.where(speed > 1e-6, frm, np.nan), z, ".", ms=2)
    axes[2].set_xlabel("wind from [deg]")
    axes[2].set_xlim(0, 360)
    for ax in axes:
        ax.set_ylabel("altitude [m]")
        ax.grid(alpha=0.3)
    fig.suptitle(f"environment along the flight: {result.name}")
    return fig


def figure_compare(results):
    """Several flights' profiles on one figure (the stability series of Figs. 6.10 and 6.12)."""
    fig, ax = new_figure(figsize=(8, 5))
    for r in results:
        ax.plot(ground_track_distance(r.series), r.series["altitude"], lw=1.3, label=r.name)
    ax.plot([0], [0], "k^", label="launch site")
    ax.set_xlabel("ground track towards the landing point [m]")
    ax.set_ylabel("altitude [m]")
    ax.set_title("trajectory profiles")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


FLIGHT_FIGURES = {"trajectory": figure_trajectory_3d, "profile": figure_profile, "ground_track": figure_ground_track,
                  "flight_data": figure_flight_data, "properties": figure_properties,
                  "environment": figure_environment}


def plot_flight(result, out_dir, fmt="png", only=None) -> list:
    from pathlib import Path

    written = []
    stem = result.name.replace(" ", "_").replace("/", "_").replace(",", "")
    for name, fn in FLIGHT_FIGURES.items():
        if only and name not in only:
            continue
        path = Path(out_dir) / f"{stem}-{name}.{fmt}"
        finish(fn(result), path, result.name)
        written.append(path)
    return written
