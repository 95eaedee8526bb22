"""Fly every stored simulation of OpenRocket's example designs through `rocketsim import` and compare.

    python benchmarks/openrocket_compare.py [../shared/reference/openrocket-examples] [--laminar] [--thesis-attitude]
                                            [--thesis-drag] [--pitch]

Imports fly with the default drag build-up (its boundary layer turbulent from the nose tip) and the default
attitude model (6dof); --pitch with the pitch model (the default before session 6). --laminar flies them with eq. 4.61's smooth-plate transition at Re 5e5 instead;
--thesis-attitude with the thesis's oscillator and the thrust along the air speed (simulation.attitude: thesis);
--thesis-drag with the thesis's section 4.5 (rocket.drag.model: thesis).

Prints three Markdown tables for benchmarks/RESULTS.md and the README: apogees against OpenRocket's stored
values, lift-off mass and CG against its stored initial values, and our coast-phase CD split against its
stored CD at the same Mach number. Designs or simulations that cannot be flown are listed with the reason.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from rocketsim_cli.config.issues import validate
from rocketsim_cli.config.loader import RawDocument
from rocketsim_cli.design import drag as dragmod
from rocketsim_cli.errors import RocketsimError
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.build_rocket import build_assembly
from rocketsim_cli.flight.solve import solve
from rocketsim_cli.io.openrocket import import_ork

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ROOT.parent / "shared" / "reference" / "openrocket-examples"


LAMINAR = False
THESIS_ATTITUDE = False
THESIS_DRAG = False
PITCH = False


def _config(path, i, allow_unstable=False):
    imp = import_ork(path, i)
    drag = imp.config["rocket"].setdefault("drag", {})
    if LAMINAR:
        drag["transition_reynolds"] = 5e5
    if THESIS_DRAG:
        drag["model"] = "thesis"
    if THESIS_ATTITUDE:
        imp.config.setdefault("simulation", {})["attitude"] = "thesis"
    if PITCH:
        imp.config.setdefault("simulation", {})["attitude"] = "pitch"
    if allow_unstable:
        imp.config["rocket"]["allow_unstable"] = True
    return imp, validate(RawDocument(imp.config, {}, path))


def apogees(folder):
    rows, failed, diffs = [], [], []
    for path in sorted(folder.glob("*.ork")):
        try:
            n = len(import_ork(path, 0).simulations)
        except RocketsimError as exc:
            failed.append((path.stem, "all", str(exc).splitlines()[0][:120]))
            continue
        for i in range(n):
            try:
                imp, cfg = _config(path, i)
                res = solve(build_flight_model(cfg))
            except RocketsimError as exc:
                failed.append((path.stem, f"sim{i}", str(exc).splitlines()[0][:120]))
                continue
            ref = float(imp.simulations[i]["flightdata"]["maxaltitude"])
            d = res.summary["apogee_m"] / ref - 1
            missing = [w for w in imp.warnings if "not represented" in w]
            if not missing:
                diffs.append(d)
            note = "not counted: " + "; ".join(missing)[:90] if missing else ""
            rows.append(f"| {path.stem} | sim{i} | {res.summary['apogee_m']:.1f} | {ref:.1f} | {d:+.1%} | {note} |")
    print("| design | simulation | rocketsim apogee m | OpenRocket stored m | difference | note |")
    print("|---|---|---|---|---|---|")
    print("\n".join(rows))
    a = np.abs(diffs)
    print(f"\n{len(a)} simulations flown and represented: median |difference| {np.median(a):.1%}, largest {a.max():.1%}; "
          f"{(a > 0.05).sum()} above 5 %, {(a > 0.15).sum()} above 15 %.\n")
    for stem, sim, why in failed:
        print(f"- not flown: {stem} {sim}: {why}")


def liftoff(stored):
    print("\n| design | mass kg ours / OR | CG m ours / OR |")
    print("|---|---|---|")
    for f in stored["files"]:
        path = Path(f["_folder"]) / f["file"]
        si = f["simulations"][0]["stored_initial"]
        try:
            _, cfg = _config(path, 0, allow_unstable=True)
            seg = build_assembly(cfg).segments[0]
        except RocketsimError as exc:
            print(f"| {path.stem} | {str(exc).splitlines()[0][:60]} | |")
            continue
        print(f"| {path.stem} | {seg.mass[0]:.4f} / {si['mass_kg']:.4f} ({seg.mass[0] / si['mass_kg'] - 1:+.1%}) "
              f"| {seg.cm[0]:.3f} / {si['cg_m']:.3f} ({seg.cm[0] / si['cg_m'] - 1:+.1%}) |")


def drag_split(stored, stems=("simple-model-rocket", "clustered-motors", "dual-parachute-deployment")):
    print("\n| design | Mach | CD ours (friction / pressure+base) | CD OpenRocket (friction / pressure / base) "
          "| difference |")
    print("|---|---|---|---|---|")  # OpenRocket does not change its drag under thrust: burning points count too
    for f in stored["files"]:
        path = Path(f["_folder"]) / f["file"]
        if path.stem not in stems:
            continue
        # the simulation with the most points between Mach 0.05 and 0.8 (before any staging)
        best = max(range(len(f["simulations"])), key=lambda i: sum(
            0.05 < p["mach"] < 0.8 for p in f["simulations"][i]["stored_cd_vs_mach_ascent"]))
        _, cfg = _config(path, best)
        asm = build_assembly(cfg)
        conf = asm.configurations[0]
        model = conf.drag_model
        for p in f["simulations"][best]["stored_cd_vs_mach_ascent"]:
            if not 0.05 < p["mach"] < 0.8:
                continue
            re_unit = p["reynolds"] / asm.length  # OpenRocket's Reynolds number is on the rocket's length
            terms = dragmod.cd_terms(model, p["mach"], re_unit)
            fric = sum(float(v) for (_, k), v in terms.items() if k == "friction")
            total = sum(float(v) for v in terms.values())
            print(f"| {path.stem} | {p['mach']:.3f} | {total:.3f} ({fric:.3f} / {total - fric:.3f}) | {p['cd']:.3f} "
                  f"({p['cd_friction']:.3f} / {p['cd_pressure']:.3f} / {p['cd_base']:.3f}) "
                  f"| {total / p['cd'] - 1:+.1%} |")


def main():
    global LAMINAR, THESIS_ATTITUDE, THESIS_DRAG, PITCH
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    LAMINAR = "--laminar" in sys.argv
    THESIS_ATTITUDE = "--thesis-attitude" in sys.argv
    THESIS_DRAG = "--thesis-drag" in sys.argv
    PITCH = "--pitch" in sys.argv
    folder = Path(args[0]) if args else DEFAULT
    stored = json.loads((folder / "stored_results.json").read_text())
    for f in stored["files"]:
        f["_folder"] = str(folder)
    apogees(folder)
    liftoff(stored)
    drag_split(stored)


if __name__ == "__main__":
    main()
