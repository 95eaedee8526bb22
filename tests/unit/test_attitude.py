"""The pitch attitude model against the thesis's eq. 3.47 and eq. 3.32, term by term, at one state."""

import math

import numpy as np
import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.kernel import layout as L
from rocketsim_cli.flight.kernel.diagnostics import NDIAG
from rocketsim_cli.flight.kernel.forces import derivatives
from tests.conftest import CONFIGS


def _rates(attitude, alpha0, speed=60.0, z=200.0, t=0.5):
    """dy/dt with the rocket climbing vertically at ``speed`` and its axis tilted by alpha0 towards east,
    the oscillator's alpha set to alpha0 too; returns (dy, diag, the property row, rho)."""
    cfg, _ = load_config(CONFIGS / "examples" / "model-rocket.yaml",
                         [f"simulation.attitude={attitude}", 'environment.wind={"model": "none"}',
                          "simulation.earth_rotation=false"])
    m = build_flight_model(cfg).kernel
    p = m.params.copy()
    y = np.zeros(L.NSTATE)
    y[L.IZ], y[L.IVZ] = z, speed
    y[L.IA] = alpha0
    y[L.IBX], y[L.IBZ] = math.sin(alpha0), math.cos(alpha0)
    dy, diag = np.empty(L.NSTATE), np.empty(NDIAG)
    prop, atm = np.empty(L.NPROP), np.empty(L.NATM)
    derivatives(p, m.flags, m.seg_off, m.seg_n, m.seg_dt, m.prop_t, m.props, m.atm, m.cd, m.lift, m.brake, t, y, L.PH_FREE, 0,
                int(m.seg_cfg[0]), 0.0, dy, diag, prop, atm)
    return dy, diag, prop, diag[5]


@pytest.mark.parametrize("alpha0", [0.01, 0.1])
def test_the_restoring_moment_is_eq_3_47_in_vector_form(alpha0):
    dy_t, _, prop, rho = _rates("thesis", alpha0)
    dy_p, diag_p, _, _ = _rates("pitch", alpha0)
    assert diag_p[-1] == pytest.approx(alpha0, rel=1e-12)  # the angle of attack from the axis
    # thesis: alpha'' = -C_ms alpha / I at rest (eq. 3.47); pitch: |w'| = C_ms sin(alpha) / I
    assert dy_t[L.IAD] < 0
    w_dot = np.array([dy_p[L.IWX], dy_p[L.IWY], dy_p[L.IWZ]])
    assert np.linalg.norm(w_dot) == pytest.approx(-dy_t[L.IAD] * math.sin(alpha0) / alpha0, rel=1e-9)
    # about b x u (here -north for an axis tilted east of a vertical air speed): turning b back towards u
    b, u = np.array([math.sin(alpha0), 0, math.cos(alpha0)]), np.array([0, 0, 1.0])
    assert np.allclose(w_dot / np.linalg.norm(w_dot), np.cross(b, u) / np.linalg.norm(np.cross(b, u)))


def test_the_thrust_acts_along_the_body_axis_with_the_normal_force_across_the_air_speed():
    alpha0 = 0.1
    dy_t, diag_t, prop, _ = _rates("thesis", alpha0)
    dy_p, diag_p, _, _ = _rates("pitch", alpha0)
    thrust, mass = prop[L.P_THRUST], prop[L.P_MASS]
    assert thrust > 1.0  # the C6 burning at 0.5 s
    q, aref, cna = diag_p[1], prop[L.P_AREF], prop[L.P_CNA]
    # along the (vertical) air speed both have T cos(alpha) (eq. 3.32); the thesis has nothing across it
    assert dy_p[L.IVZ] == pytest.approx(dy_t[L.IVZ], rel=1e-12)
    assert dy_t[L.IVX] == pytest.approx(0.0, abs=1e-12)
    # pitch: T sin(alpha) + q A CNa sin(alpha) towards where the nose points (east)
    assert dy_p[L.IVX] == pytest.approx((thrust + q * aref * cna) * math.sin(alpha0) / mass, rel=1e-9)


def test_the_axis_turns_with_its_angular_velocity():
    cfg, _ = load_config(CONFIGS / "examples" / "model-rocket.yaml", ["simulation.attitude=pitch"])
    m = build_flight_model(cfg).kernel
    y = np.zeros(L.NSTATE)
    y[L.IZ], y[L.IVZ], y[L.IBZ] = 200.0, 60.0, 1.0
    y[L.IWY] = 0.3  # rad/s about north: the axis (up) turns towards east at 0.3 rad/s
    dy, diag = np.empty(L.NSTATE), np.empty(NDIAG)
    derivatives(m.params, m.flags, m.seg_off, m.seg_n, m.seg_dt, m.prop_t, m.props, m.atm, m.cd, m.lift, m.brake, 0.5, y, L.PH_FREE,
                0, int(m.seg_cfg[0]), 0.0, dy, diag, np.empty(L.NPROP), np.empty(L.NATM))
    assert (dy[L.IBX], dy[L.IBY], dy[L.IBZ]) == pytest.approx((0.3, 0.0, 0.0), abs=1e-12)  # b' = w x b


def test_without_wind_the_two_models_agree():
    # no wind, no angle of attack: the axis stays on the air speed and the pitch model is the thesis's model
    out = {}
    for att in ("thesis", "pitch"):
        cfg, _ = load_config(CONFIGS / "thesis" / "hpr.yaml", [f"simulation.attitude={att}",
                                                               'environment.wind={"model": "none"}'])
        from rocketsim_cli.flight.solve import solve

        out[att] = solve(build_flight_model(cfg)).summary["apogee_m"]
    assert out["pitch"] == pytest.approx(out["thesis"], rel=1e-3)
