"""The kernel compiled and as plain Python give the same flight; gusts restart the angle of attack."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.solve import solve
from tests.conftest import CONFIGS, ROOT

SCRIPT = """
import json, sys
from rocketsim_cli.config.issues import load_config
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.solve import solve
cfg, _ = load_config(sys.argv[1], ["simulation.output_rate=2", "simulation.max_time=12"])
r = solve(build_flight_model(cfg))
print(json.dumps({k: r.summary[k] for k in ("apogee_m", "apogee_time_s", "max_speed_mps")}))
"""


def test_numba_disabled_kernel_gives_the_same_flight():
    path = str(CONFIGS / "examples" / "model-rocket.yaml")
    out = {}
    for flag in ("0", "1"):
        env = dict(os.environ, NUMBA_DISABLE_JIT=flag)
        r = subprocess.run([sys.executable, "-c", SCRIPT, path], capture_output=True, text=True, env=env, cwd=ROOT,
                           timeout=600)
        assert r.returncode == 0, r.stderr
        out[flag] = json.loads(r.stdout)
    for k in out["0"]:
        assert out["1"][k] == pytest.approx(out["0"][k], rel=1e-9)


@pytest.mark.parametrize("attitude", ["thesis", "pitch", "6dof"])
def test_a_gust_restarts_the_angle_of_attack_oscillation_fig_5_14(attitude):
    cfg, _ = load_config(CONFIGS / "thesis" / "model-rocket.yaml",
                         ['environment.gusts=[{"time": 2.0, "speed": 25}]', "simulation.output_rate=200",
                          f"simulation.attitude={attitude}"])
    r = solve(build_flight_model(cfg))
    s = r.series
    t, a = s["time"], np.abs(s["angle_of_attack"])
    before = a[(t > 1.5) & (t < 1.999)].max()
    after = a[(t >= 2.0) & (t < 2.3)].max()
    assert before < 1.0 and after > 10.0  # Fig. 5.14: a 25 m/s gust at 2 s gives an oscillation of ~10 deg
    assert a[(t > 3.5) & (t < 4.0)].max() < 0.2 * after  # and it damps out
    assert any(e.name == "gust 1" for e in r.events)


def test_a_non_finite_value_fails_the_flight_and_is_never_replaced():
    """NaN in the drag table above Mach 0.2: the flight stops where its numbers stop (status not_finite, the
    series finite up to there), never a series with zeros put in; NaN from the start cannot fly at all."""
    import numpy as np
    import pytest

    from rocketsim_cli.api import load
    from rocketsim_cli.errors import IntegrationError
    from rocketsim_cli.flight.solve import solve

    case = load(CONFIGS / "examples" / "model-rocket.yaml")
    model = case.build()
    from rocketsim_cli.design.drag import MACH_GRID

    cd = model.kernel.cd
    cd[:, MACH_GRID > 0.15, :] = np.nan
    r = solve(model)
    assert not r.complete and r.status == "not_finite" and "infinite" in r.reason
    assert all(np.all(np.isfinite(v)) for v in r.series.values())
    assert r.summary["landing_time_s"] is None and r.series["mach"].max() < 0.2
    cd[:] = np.nan
    with pytest.raises(IntegrationError, match="not finite at lift-off"):
        solve(model)


def test_a_flight_beyond_the_tables_says_so():
    """The kernel holds a table's end value past its range; the summary, the warnings and `check` say so."""
    import numpy as np

    from rocketsim_cli.flight.solve import outside_tables

    calm = {"mach": np.array([0.1, 2.0]), "reynolds_per_m": np.array([1e5, 1e7]), "altitude": np.array([0, 5e4])}
    assert outside_tables(calm) == []
    wild = {"mach": np.array([0.1, 7.5]), "reynolds_per_m": np.array([1e5, 3e9]), "altitude": np.array([0, 1.2e6])}
    notes = outside_tables(wild)
    assert len(notes) == 3 and "Mach 7.50 is beyond the drag tables (Mach 6)" in notes[0]
    assert "1200 km is above the atmosphere table (1000 km)" in notes[2]


def test_the_kernel_stops_a_flight_that_would_not_end(monkeypatch):
    """A guard on the number of steps (a flight with a fixed step far too small for its time): it stops with its
    reason instead of running for hours. The guard's count is a compile-time constant; here a tiny fixed step
    over a long flight reaches it."""
    from rocketsim_cli.api import load
    from rocketsim_cli.flight.kernel import layout as L

    case = load(CONFIGS / "examples" / "model-rocket.yaml", {"simulation.step": "1e-5 s", "simulation.output_rate": 1})
    flight = case.fly()
    assert not flight.complete and flight.status == "too_many_steps"
    assert f"{L.MAX_STEPS:,} steps" in flight.reason and flight.series["time"][-1] < 30.0
