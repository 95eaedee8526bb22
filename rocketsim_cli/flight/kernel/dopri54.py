"""Dormand-Prince 5(4) step with its error estimate and Hairer's 4th-order dense output (contd5)."""

import math

import numpy as np

from rocketsim_cli.flight.kernel.forces import derivatives, derivatives_once
from rocketsim_cli.flight.kernel.jit import njit, njit_inline
from rocketsim_cli.flight.kernel.layout import IA, NSTATE

# The angle of attack (and the body axis it comes from) enters as cos(alpha) on the thrust (eq. 3.32), alpha^2
# in the induced drag and sin(alpha) across the air speed: an absolute error of 1e-4 there tilts the thrust by
# 1e-4 rad for the moment it lasts, so their tolerance is looser than the positions'.
ALPHA_ATOL_FACTOR = 100.0

C2, C3, C4, C5 = 0.2, 0.3, 0.8, 8.0 / 9.0
A21 = 0.2
A31, A32 = 3.0 / 40.0, 9.0 / 40.0
A41, A42, A43 = 44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0
A51, A52, A53, A54 = 19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0
A61, A62, A63, A64, A65 = 9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0
A71, A73, A74, A75, A76 = 35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0
# the Butcher tableau by rows (stage s uses A[s, :s]; row 6 is the 5th-order solution, evaluated at t + h)
TABLEAU_A = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [A21, 0.0, 0.0, 0.0, 0.0, 0.0],
    [A31, A32, 0.0, 0.0, 0.0, 0.0],
    [A41, A42, A43, 0.0, 0.0, 0.0],
    [A51, A52, A53, A54, 0.0, 0.0],
    [A61, A62, A63, A64, A65, 0.0],
    [A71, 0.0, A73, A74, A75, A76],
])
TABLEAU_C = np.array([0.0, C2, C3, C4, C5, 1.0, 1.0])
E1, E3, E4, E5, E6, E7 = 71.0 / 57600.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0
D1, D3, D4 = -12715105075.0 / 11282082432.0, 87487479700.0 / 32700410799.0, -10690763975.0 / 1880347072.0
D5, D6, D7 = 701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0


@njit_inline
def stage_state(y, k, s, h, n, dst):
    """The argument of stage s: dst = y + h sum_j a_sj k_j over the first n components."""
    for i in range(n):
        acc = 0.0
        for j in range(s):
            acc += TABLEAU_A[s, j] * k[j, i]
        dst[i] = y[i] + h * acc


@njit_inline
def carry(y, n, ytmp, ynew, cont):
    """Components n.. rest: carried over into the stage arguments, the new state and the dense output."""
    for i in range(n, y.shape[0]):
        ytmp[i] = y[i]
        ynew[i] = y[i]
        cont[0, i] = y[i]
        cont[1, i] = 0.0
        cont[2, i] = 0.0
        cont[3, i] = 0.0
        cont[4, i] = 0.0


@njit_inline
def error_and_dense(y, ynew, k, h, n, cont, rtol, atol, n_tight):
    """The scaled RMS error of the embedded 4th-order solution over the first n components (those from n_tight on
    with ALPHA_ATOL_FACTOR times atol) and the dense coefficients ``cont`` of the step."""
    err = 0.0
    for i in range(n):
        e = h * (E1 * k[0, i] + E3 * k[2, i] + E4 * k[3, i] + E5 * k[4, i] + E6 * k[5, i] + E7 * k[6, i])
        sc = (atol if i < n_tight else atol * ALPHA_ATOL_FACTOR) + rtol * max(abs(y[i]), abs(ynew[i]))
        err += (e / sc) ** 2
        ydiff = ynew[i] - y[i]
        bspl = h * k[0, i] - ydiff
        cont[0, i] = y[i]
        cont[1, i] = ydiff
        cont[2, i] = bspl
        cont[3, i] = ydiff - h * k[6, i] - bspl
        cont[4, i] = h * (D1 * k[0, i] + D3 * k[2, i] + D4 * k[3, i] + D5 * k[4, i] + D6 * k[5, i] + D7 * k[6, i])
    return math.sqrt(err / n)


@njit
def step(P, FL, SO, SN, SD, PT, PR, AT, CD, KI, BR, t, y, h, phase, seg, cfg, cda, k, ytmp, ynew, cont, diag, prop, atm,
         rtol, atol, n):
    """One step from (t, y) with k[0] = f(t, y) already known. Fills ynew, k[6] = f(t+h, ynew) and the dense
    coefficients ``cont`` (5, NSTATE). Returns the scaled error norm. Only the first ``n`` components move
    (the attitude states rest outside the phases and models that use them): the others are carried over."""
    carry(y, n, ytmp, ynew, cont)
    # the six stages after k[0], one call site of the (inlined) right-hand side: numba compiles its body once
    for s in range(1, 7):
        dst = ytmp if s < 6 else ynew
        stage_state(y, k, s, h, n, dst)
        derivatives_once(P, FL, SO, SN, SD, PT, PR, AT, CD, KI, BR, t + TABLEAU_C[s] * h, dst, phase, seg, cfg, cda, k[s], diag,
                         prop, atm)
    return error_and_dense(y, ynew, k, h, n, cont, rtol, atol, IA)


@njit
def dense(cont, theta, out):
    """State at t + theta h (0 <= theta <= 1) from the dense coefficients."""
    th1 = 1.0 - theta
    for i in range(cont.shape[1]):
        out[i] = cont[0, i] + theta * (cont[1, i] + th1 * (cont[2, i] + theta * (cont[3, i] + th1 * cont[4, i])))


GAMMA_ROS2 = 1.0 + 1.0 / math.sqrt(2.0)


@njit_inline
def ros2_first(k, y, h, ytmp, kdrag, ux, uy, uz):
    """ROS2's first stage: k1 = W^-1 f(y_n) into k[1], its argument y + h k1 into ytmp. Returns (gh, c, d)."""
    g = GAMMA_ROS2
    un = math.sqrt(ux * ux + uy * uy + uz * uz)
    c = 1.0 + g * h * kdrag * un
    d = g * h * kdrag / un if un > 1e-12 else 0.0
    _w_solve(k[0], k[1], g * h, c, d, ux, uy, uz)
    for i in range(y.shape[0]):
        ytmp[i] = y[i] + h * k[1, i]
    return g * h, c, d


@njit_inline
def ros2_second(k, y, h, ynew, gh, c, d, ux, uy, uz):
    """ROS2's second stage from k[2] = f(t + h, y + h k1): k2 = W^-1 (k[2] - 2 k1) into k[4], ynew."""
    for i in range(y.shape[0]):
        k[3, i] = k[2, i] - 2.0 * k[1, i]
    _w_solve(k[3], k[4], gh, c, d, ux, uy, uz)
    for i in range(y.shape[0]):
        ynew[i] = y[i] + h * (1.5 * k[1, i] + 0.5 * k[4, i])


@njit_inline
def ros2_error_and_dense(k, y, ynew, h, cont, rtol, atol):
    """With k[6] = f(t + h, ynew): the scaled error of the embedded first-order solution and the cubic Hermite
    dense coefficients."""
    n = y.shape[0]
    err = 0.0
    for i in range(n):
        e = 0.5 * h * (k[1, i] + k[4, i])
        sc = atol + rtol * max(abs(y[i]), abs(ynew[i]))
        err += (e / sc) ** 2
        ydiff = ynew[i] - y[i]
        bspl = h * k[0, i] - ydiff
        cont[0, i] = y[i]
        cont[1, i] = ydiff
        cont[2, i] = bspl
        cont[3, i] = ydiff - h * k[6, i] - bspl
        cont[4, i] = 0.0
    return math.sqrt(err / n)


@njit
def step_ros2(P, FL, SO, SN, SD, PT, PR, AT, CD, KI, BR, t, y, h, phase, seg, cfg, cda, k, ytmp, ynew, cont, diag, prop, atm,
              rtol, atol, kdrag, ux, uy, uz):
    """One step of the L-stable two-stage Rosenbrock-W method ROS2 (Verwer et al. 1999) for the descent under
    canopies, where the drag relaxation (time constant Vt / 2g) holds an explicit step near 0.9 s.

    W = I - gamma h J with J the drag's velocity Jacobian -k (|u| I + u u^T / |u|) at the step's start
    (k = rho CdA / 2m, u the air speed); positions follow explicitly. k[0] = f(t, y) is given; fills ynew,
    k[6] = f(t + h, ynew) and the cubic Hermite dense coefficients. Returns the scaled error norm of the
    embedded first-order solution."""
    gh, c, d = ros2_first(k, y, h, ytmp, kdrag, ux, uy, uz)
    derivatives_once(P, FL, SO, SN, SD, PT, PR, AT, CD, KI, BR, t + h, ytmp, phase, seg, cfg, cda, k[2], diag, prop, atm)
    ros2_second(k, y, h, ynew, gh, c, d, ux, uy, uz)
    derivatives_once(P, FL, SO, SN, SD, PT, PR, AT, CD, KI, BR, t + h, ynew, phase, seg, cfg, cda, k[6], diag, prop, atm)
    return ros2_error_and_dense(k, y, ynew, h, cont, rtol, atol)


@njit
def _w_solve(f, out, gh, c, d, ux, uy, uz):
    """out = (I - gamma h J)^-1 f for J = [[0, I], [0, Jv]] on (position, velocity); other components: f."""
    for i in range(NSTATE):
        out[i] = f[i]
    # velocity block: M = c I + d u u^T (Sherman-Morrison)
    fu = f[3] * ux + f[4] * uy + f[5] * uz
    u2 = ux * ux + uy * uy + uz * uz
    s = d * fu / (c + d * u2)
    out[3] = (f[3] - s * ux) / c
    out[4] = (f[4] - s * uy) / c
    out[5] = (f[5] - s * uz) / c
    # positions: k_r = f_r + gamma h k_v
    out[0] = f[0] + gh * out[3]
    out[1] = f[1] + gh * out[4]
    out[2] = f[2] + gh * out[5]
