"""Dispersion throughput of the thesis HPR case (full drag model): serial, local processes, Dask LocalCluster.

Run: .venv/bin/python benchmarks/bench_dispersion.py [runs]
"""

from __future__ import annotations

import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rocketsim_cli.config.issues import load_config  # noqa: E402
from rocketsim_cli.dispersion.batch import run_dispersion  # noqa: E402


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    cfg, doc = load_config(ROOT / "configs" / "thesis" / "hpr-dispersion.yaml")
    run_dispersion(doc, cfg, runs=20, executor="serial")  # warm: numba cache, motor files
    for executor, workers in (("serial", 1), ("processes", 2), ("dask", 2)):
        n = runs if executor != "serial" else max(runs // 4, 50)
        r = run_dispersion(doc, cfg, runs=n, executor=executor, workers=workers)
        print(f"{executor:10s} workers={workers} runs={n:6d} {r.elapsed_s:7.2f} s {n / r.elapsed_s:8.1f} flights/s "
              f"failures={len(r.failures)}")
    cmd = [str(ROOT / ".venv" / "bin" / "rocketsim"), "dispersion", str(ROOT / "configs/thesis/hpr-dispersion.yaml"),
           "--runs", "10000", "--out", "/tmp/rocketsim-bench", "--json"]
    t = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    wall = time.perf_counter() - t
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    print(f"rocketsim dispersion --runs 10000 as a process: {wall:.1f} s wall, peak RSS of a process {peak:.0f} MB")


if __name__ == "__main__":
    main()
