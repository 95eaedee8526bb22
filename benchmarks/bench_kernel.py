"""CPU per flight of the thesis HPR dispersion's base rocket in each attitude model (the lean outputs a
dispersion sample flies with), and per dispersion sample in this process (model_for + the flight).

Run: .venv/bin/python benchmarks/bench_kernel.py [--calls 40] [--repeats 5] [--samples 300]
Prints min / median / max over the repeats (record results in RESULTS.md).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rocketsim_cli.config.issues import load_config  # noqa: E402
from rocketsim_cli.dispersion.batch import run_dispersion  # noqa: E402
from rocketsim_cli.dispersion.run import _Buffers, _factory, lean_flight  # noqa: E402

CONFIG = ROOT / "configs" / "thesis" / "hpr-dispersion.yaml"


def line(name, xs, unit="ms"):
    return f"{name:34s} min {min(xs):7.3f}  median {statistics.median(xs):7.3f}  max {max(xs):7.3f} {unit}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--calls", type=int, default=40)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--samples", type=int, default=300)
    a = ap.parse_args()
    for attitude in ("thesis", "pitch", "6dof"):
        cfg, doc = load_config(CONFIG, [f"simulation.attitude={attitude}"])
        base = _factory(doc.data, str(doc.path), ()).base
        b = _Buffers(20000)
        lean_flight(base, b)  # compile or load the cache
        flights = []
        for _ in range(a.repeats):
            t = time.process_time()
            for _ in range(a.calls):
                lean_flight(base, b)
            flights.append((time.process_time() - t) / a.calls * 1e3)
        samples = []
        for _ in range(a.repeats):
            t = time.process_time()
            run_dispersion(doc, cfg, runs=a.samples, executor="serial")
            samples.append((time.process_time() - t) / a.samples * 1e3)
        print(line(f"{attitude}: lean flight of the base", flights))
        print(line(f"{attitude}: dispersion sample, serial", samples))


if __name__ == "__main__":
    main()
