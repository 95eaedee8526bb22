"""Speed of the 6-DOF kernel (simulation.attitude: 6dof) against the pitch model on the same rockets, the NASA
check-cases, and the dispersion throughput of the thesis HPR case in 6-DOF.

CPU time per flight (time.process_time), min/median/max over interleaved runs: pitch and 6dof alternate so that
both see the same machine state. Run: .venv/bin/python benchmarks/bench_six_dof.py [dispersion runs]
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rocketsim_cli.config.issues import load_config  # noqa: E402
from rocketsim_cli.dispersion.batch import run_dispersion  # noqa: E402
from rocketsim_cli.flight.build import build_flight_model  # noqa: E402
from rocketsim_cli.flight.solve import run_kernel  # noqa: E402

ROCKETS = ("examples/calisto.yaml", "thesis/model-rocket.yaml", "thesis/hpr.yaml", "thesis/sounding-rocket.yaml")
NESC = ("verification/nesc/nesc-02.yaml", "verification/nesc/nesc-09.yaml", "verification/nesc/nesc-17.yaml")


def cpu(fn) -> float:
    t = time.process_time()
    fn()
    return time.process_time() - t


def spread(xs) -> str:
    return (f"min {min(xs) * 1000:7.2f}  median {statistics.median(xs) * 1000:7.2f}  max {max(xs) * 1000:7.2f} ms")


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    for path in ROCKETS:
        models = {a: build_flight_model(load_config(ROOT / "configs" / path, [f"simulation.attitude={a}"])[0])
                  for a in ("pitch", "6dof")}
        for m in models.values():
            run_kernel(m)  # compile or load the cache
        times = {a: [] for a in models}
        for _ in range(15):
            for a, m in models.items():
                times[a].append(cpu(lambda: run_kernel(m)))
        for a, xs in times.items():
            print(f"{path:32s} {a:6s} kernel CPU {spread(xs)}")
    for path in NESC:
        m = build_flight_model(load_config(ROOT / "configs" / path)[0])
        run_kernel(m)
        print(f"{path:32s} 6dof   kernel CPU {spread([cpu(lambda: run_kernel(m)) for _ in range(10)])}")
    for attitude in ("pitch", "6dof"):
        cfg, doc = load_config(ROOT / "configs" / "thesis" / "hpr-dispersion.yaml", [f"simulation.attitude={attitude}"])
        doc.data["simulation"]["attitude"] = attitude
        run_dispersion(doc, cfg, runs=20, executor="serial")
        for executor, workers in (("serial", 1), ("processes", 2)):
            n = runs if executor != "serial" else max(runs // 4, 50)
            r = run_dispersion(doc, cfg, runs=n, executor=executor, workers=workers)
            print(f"hpr-dispersion {attitude:6s} {executor:10s} workers={workers} runs={n:6d} {r.elapsed_s:7.2f} s "
                  f"{n / r.elapsed_s:8.1f} flights/s failures={len(r.failures)}")


if __name__ == "__main__":
    main()
