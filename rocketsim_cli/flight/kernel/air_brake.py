"""The air brake's deployment at its sampling instants: a schedule against time or altitude, or the apogee
controller, which predicts the rest of the coast with the rocket's own drag tables and atmosphere and opens the
brake as far as the predicted apogee is above the target.

The deployment is state component IBRK (0 closed, 1 open), held between samples; each sample moves it towards
the command by at most params[PR_BRK_STEP] (the brake's travel time over the sampling period), as a servo does.
"""

import math

import numpy as np

from rocketsim_cli.constants import G0_MPS2
from rocketsim_cli.flight.kernel.interp import atmosphere_rows, drag_table, with_brake
from rocketsim_cli.flight.kernel.jit import njit
from rocketsim_cli.flight.kernel.layout import (
    A_MU, A_RHO, A_SOUND, A_WE, A_WN, BRK_ALTITUDE, BRK_APOGEE, BRK_NONE, BRK_TIME, FL_CD_AOA, FL_GRAVITY, GRAV_CONSTANT, IBRK, PR_BRK_MODE,
    PR_BRK_DT, PR_BRK_OVERRIDE, PR_BRK_STEP, PR_BRK_T0, PR_BRK_TARGET, PR_DMACH, PR_DRE, PR_DU, PR_H0, PR_MACH0, PR_MU, PR_R0, PR_RE0,
)

COAST_STEPS = 48  # RK4 steps of the predicted coast (its duration estimated as v_z / g; more where drag is weak)
MAX_COAST_STEPS = 2000
ROOT_ITERATIONS = 30
INF = 1e300
APOGEE_TOL_M = 0.05  # the predicted apogee's distance from the target where the search stops


@njit
def _gravity(p, fl, z):
    if fl[FL_GRAVITY] == GRAV_CONSTANT or p[PR_R0] <= 0.0:
        return G0_MPS2
    r = p[PR_R0] + z
    return p[PR_MU] / (r * r)  # eq. 3.34


@njit
def _coast_rate(p, fl, atm_t, cd_t, brake_t, cfg, k_area, z, ve, vn, vz, dep, atm, out):
    """The point mass's acceleration (east, north, up) at height z with the brake held at dep: drag along the air
    speed (eq. 3.33, the axis on the air speed: no induced drag) and gravity."""
    atmosphere_rows(atm_t, p[PR_H0], p[PR_DU], z, atm)
    ux, uy, uz = ve - atm[A_WE], vn - atm[A_WN], vz
    vair = math.sqrt(ux * ux + uy * uy + uz * uz)
    mach = vair / atm[A_SOUND] if atm[A_SOUND] > 0.0 else 0.0
    re_unit = atm[A_RHO] * vair / atm[A_MU] if atm[A_MU] > 0.0 else 0.0
    cd = with_brake(drag_table(cd_t, p[PR_MACH0], p[PR_DMACH], p[PR_RE0], p[PR_DRE], cfg, mach, re_unit, 0.0,
                               fl[FL_CD_AOA]), brake_t,
                    p[PR_MACH0], p[PR_DMACH], dep, mach, p[PR_BRK_OVERRIDE])
    kd = 0.5 * atm[A_RHO] * vair * k_area * cd
    out[0] = -kd * ux
    out[1] = -kd * uy
    out[2] = -kd * uz - _gravity(p, fl, z)


@njit
def coast_apogee(p, fl, atm_t, cd_t, brake_t, cfg, mass, aref, z, ve, vn, vz, dep, atm):
    """The apogee height the rocket would reach from (z, v) coasting with the brake held at ``dep``: RK4 in fixed
    steps of about 1/48 of the remaining climb's duration, the apogee from the last step by constant acceleration."""
    if vz <= 0.0:
        return z
    k_area = aref / mass
    h = max(vz / _gravity(p, fl, z) / COAST_STEPS, 1e-3)
    a1 = np.empty(3)
    a2 = np.empty(3)
    a3 = np.empty(3)
    a4 = np.empty(3)
    for _ in range(MAX_COAST_STEPS):
        _coast_rate(p, fl, atm_t, cd_t, brake_t, cfg, k_area, z, ve, vn, vz, dep, atm, a1)
        _coast_rate(p, fl, atm_t, cd_t, brake_t, cfg, k_area, z + 0.5 * h * vz, ve + 0.5 * h * a1[0],
                    vn + 0.5 * h * a1[1], vz + 0.5 * h * a1[2], dep, atm, a2)
        _coast_rate(p, fl, atm_t, cd_t, brake_t, cfg, k_area, z + 0.5 * h * (vz + 0.5 * h * a1[2]),
                    ve + 0.5 * h * a2[0], vn + 0.5 * h * a2[1], vz + 0.5 * h * a2[2], dep, atm, a3)
        _coast_rate(p, fl, atm_t, cd_t, brake_t, cfg, k_area, z + h * (vz + 0.5 * h * a2[2]), ve + h * a3[0],
                    vn + h * a3[1], vz + h * a3[2], dep, atm, a4)
        vz1 = vz + h / 6.0 * (a1[2] + 2.0 * a2[2] + 2.0 * a3[2] + a4[2])
        z1 = z + h * vz + h * h / 6.0 * (a1[2] + a2[2] + a3[2])
        if vz1 <= 0.0:
            tau = h * vz / (vz - vz1)  # where v_z reaches 0, v_z linear over the step
            return z + 0.5 * vz * tau
        ve += h / 6.0 * (a1[0] + 2.0 * a2[0] + 2.0 * a3[0] + a4[0])
        vn += h / 6.0 * (a1[1] + 2.0 * a2[1] + 2.0 * a3[1] + a4[1])
        z, vz = z1, vz1
    return z


@njit
def _schedule(sched, x):
    """The schedule's deployment at x (time or altitude), linear between its rows, held beyond them."""
    n = sched.shape[0]
    if x <= sched[0, 0]:
        return sched[0, 1]
    for i in range(1, n):
        if x <= sched[i, 0]:
            x0, x1 = sched[i - 1, 0], sched[i, 0]
            w = (x - x0) / (x1 - x0) if x1 > x0 else 1.0
            return sched[i - 1, 1] + w * (sched[i, 1] - sched[i - 1, 1])
    return sched[n - 1, 1]


@njit
def brake_command(p, fl, atm_t, cd_t, brake_t, sched, cfg, mass, aref, t, z, ve, vn, vz, apogee_found, atm):
    """The deployment the brake is sent to at this sample: the schedule's, or the controller's, the deployment
    held for the rest of the coast that brings the predicted apogee to the target (closed when even a closed brake
    stays below it or after apogee, open when even an open one overshoots)."""
    mode = p[PR_BRK_MODE]
    if mode == BRK_TIME:
        return _schedule(sched, t)
    if mode == BRK_ALTITUDE:
        return _schedule(sched, z)
    if mode != BRK_APOGEE or apogee_found or vz <= 0.0:
        return 0.0
    target = p[PR_BRK_TARGET]
    f0 = coast_apogee(p, fl, atm_t, cd_t, brake_t, cfg, mass, aref, z, ve, vn, vz, 0.0, atm) - target
    if f0 <= 0.0:
        return 0.0
    f1 = coast_apogee(p, fl, atm_t, cd_t, brake_t, cfg, mass, aref, z, ve, vn, vz, 1.0, atm) - target
    if f1 >= 0.0:
        return 1.0
    # the apogee falls as the brake opens: Illinois on [0, 1] (f > 0 at a, < 0 at b)
    a, b, fa, fb = 0.0, 1.0, f0, f1
    side = 0
    c = 0.5
    for _ in range(ROOT_ITERATIONS):
        c = (a * fb - b * fa) / (fb - fa)
        fc = coast_apogee(p, fl, atm_t, cd_t, brake_t, cfg, mass, aref, z, ve, vn, vz, c, atm) - target
        if abs(fc) < APOGEE_TOL_M or b - a < 1e-6:
            break
        if fc > 0.0:
            a, fa = c, fc
            if side == 1:
                fb *= 0.5
            side = 1
        else:
            b, fb = c, fc
            if side == -1:
                fa *= 0.5
            side = -1
    return c


@njit
def move_brake(p, y, command):
    """Moves the deployment y[IBRK] towards ``command`` by at most the travel of one sampling period. Returns
    whether it moved."""
    step = p[PR_BRK_STEP]
    d = y[IBRK]
    c = min(max(command, 0.0), 1.0)
    new = c if step <= 0.0 else d + min(max(c - d, -step), step)
    if new == d:
        return False
    y[IBRK] = new
    return True


@njit
def first_sample(p, t):
    """The index of the first sampling instant at or after t (instants PR_BRK_T0 + k PR_BRK_DT)."""
    if p[PR_BRK_MODE] == BRK_NONE or p[PR_BRK_DT] <= 0.0:
        return np.int64(0)
    k = math.ceil((t - p[PR_BRK_T0]) / p[PR_BRK_DT] - 1e-9)
    return np.int64(max(k, 0))


@njit
def sample_time(p, k):
    """The k-th sampling instant; INF without a brake."""
    if p[PR_BRK_MODE] == BRK_NONE or p[PR_BRK_DT] <= 0.0:
        return INF
    return p[PR_BRK_T0] + k * p[PR_BRK_DT]


@njit
def sample(p, fl, atm_t, cd_t, brake_t, sched, cfg, mass, aref, t, z, ve, vn, vz, apogee_found, y, atm):
    """One sampling instant: the command from the state on the site's axes (height above the ground, velocity
    east/north/up), the deployment moved towards it. Returns whether it moved."""
    c = brake_command(p, fl, atm_t, cd_t, brake_t, sched, cfg, mass, aref, t, z, ve, vn, vz, apogee_found, atm)
    return move_brake(p, y, c)
