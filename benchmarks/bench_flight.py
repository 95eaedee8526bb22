"""Speed of one flight of the thesis model rocket: kernel alone, build + kernel, and the whole `rocketsim fly`.

Run: .venv/bin/python benchmarks/bench_flight.py   (results go into benchmarks/RESULTS.md by hand)
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rocketsim_cli.config.issues import load_config  # noqa: E402
from rocketsim_cli.flight.build import build_flight_model  # noqa: E402
from rocketsim_cli.flight.solve import run_kernel, solve  # noqa: E402


def timed(fn, n):
    out = []
    for _ in range(n):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return statistics.median(out), min(out)


def main():
    for name in ("model-rocket.yaml", "sounding-rocket.yaml", "hpr.yaml"):
        cfg, _ = load_config(ROOT / "configs" / "thesis" / name)
        t0 = time.perf_counter()
        model = build_flight_model(cfg)
        run_kernel(model)
        first = time.perf_counter() - t0
        k_med, k_min = timed(lambda: run_kernel(model), 20)
        b_med, b_min = timed(lambda: solve(build_flight_model(cfg)), 5)
        print(f"{name:24s} first (incl. numba cache load/compile) {first * 1000:8.1f} ms | kernel median "
              f"{k_med * 1000:7.2f} ms (min {k_min * 1000:.2f}) | build+kernel+result median {b_med * 1000:7.1f} ms")
    cmd = [str(ROOT / ".venv" / "bin" / "rocketsim"), "fly", str(ROOT / "configs/thesis/model-rocket.yaml"),
           "--out", "/tmp/rocketsim-bench", "--json"]
    walls = []
    for _ in range(3):
        t = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        walls.append(time.perf_counter() - t)
    print(f"rocketsim fly model-rocket.yaml as a process: median {statistics.median(walls):.2f} s")


if __name__ == "__main__":
    main()
