"""Seeded fuzzing of config files: mutants of the shipped configs through load, validate, build and fly.

    .venv/bin/python tools/fuzz_configs.py [--mutants 10000] [--seed 1] [--timeout 20]

Every mutant must end in one of three ways: a typed library error (what the CLI reports with exit 2, or exit
3 for a flight that cannot be computed), a flight that lands, or a flight that stops with its reason. Any
other exception, a mutant running past --timeout seconds, or one growing past the memory limit is a finding;
the script prints each with its seed and exits 1. The test suite runs a few hundred of the same mutants
(tests/property/test_config_fuzz.py); this is the long job.
"""

from __future__ import annotations

import argparse
import random
import resource
import signal
import sys
import traceback
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.property.mutants import SOURCES, mutant_text  # noqa: E402


class Timeout(Exception):
    pass


def _alarm(signum, frame):
    raise Timeout()


def run_one(text: str, tmp: Path) -> str:
    """'ok', 'error:<Type>' or raises what escaped."""
    from rocketsim_cli.api import load
    from rocketsim_cli.errors import RocketsimError

    path = tmp / "mutant.yaml"
    path.write_text(text, encoding="utf-8", errors="surrogateescape")
    try:
        flight = load(path).fly()
    except RocketsimError as exc:
        return f"error:{type(exc).__name__}"
    return "landed" if flight.complete else f"stopped:{flight.status}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mutants", type=int, default=10000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=int, default=20)
    ap.add_argument("--memory-gb", type=float, default=4.0)
    a = ap.parse_args()
    limit = int(a.memory_gb * 2**30)
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    signal.signal(signal.SIGALRM, _alarm)
    import tempfile

    tmp = Path(tempfile.mkdtemp())
    outcomes: dict[str, int] = {}
    findings = []
    for i in range(a.mutants):
        seed = a.seed * 1_000_003 + i
        text = mutant_text(random.Random(seed))
        signal.alarm(a.timeout)
        try:
            out = run_one(text, tmp)
        except Timeout:
            out = "TIMEOUT"
            findings.append((seed, "timeout", ""))
        except MemoryError:
            out = "MEMORY"
            findings.append((seed, "memory", ""))
        except Exception as exc:  # noqa: BLE001 - exactly what this script looks for
            out = f"CRASH:{type(exc).__name__}"
            findings.append((seed, repr(exc)[:200], traceback.format_exc(limit=3)))
        finally:
            signal.alarm(0)
        key = out.split(":")[0] if out.startswith("error") else out
        outcomes[key] = outcomes.get(key, 0) + 1
        if (i + 1) % 500 == 0:
            print(f"{i + 1} mutants: {dict(sorted(outcomes.items()))}", flush=True)
    print(f"{a.mutants} mutants of {len(SOURCES)} configs: {dict(sorted(outcomes.items()))}")
    for seed, what, tb in findings[:50]:
        print(f"FINDING seed {seed}: {what}\n{tb}")
    sys.exit(1 if findings else 0)


if __name__ == "__main__":
    main()
