"""Dormand-Prince 5(4) step with its error estimate and Hairer's 4th-order dense output (contd5)."""

import math

import numpy as np

from rocketsim_cli.flight.kernel.forces import NDIAG, derivatives
from rocketsim_cli.flight.kernel.jit import njit, njit_inline
from rocketsim_cli.flight.kernel.layout import NSTATE

C2, C3, C4, C5 = 0.2, 0.3, 0.8, 8.0 / 9.0
A21 = 0.2
A31, A32 = 3.0 / 40.0, 9.0 / 40.0
A41, A42, A43 = 44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0
A51, A52, A53, A54 = 19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0
A61, A62, A63, A64, A65 = 9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0
A71, A73, A74, A75, A76 = 35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0
E1, E3, E4, E5, E6, E7 = 71.0 / 57600.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0
D1, D3, D4 = -12715105075.0 / 11282082432.0, 87487479700.0 / 32700410799.0, -10690763975.0 / 1880347072.0
D5, D6, D7 = 701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0


@njit
def step(P, SO, SN, SD, PT, PR, AT, CD, KI, t, y, h, phase, seg, cfg, cda, k, ytmp, ynew, cont, diag, prop, atm,
         rtol, atol):
    """One step from (t, y) with k[0] = f(t, y) already known. Fills ynew, k[6] = f(t+h, ynew) and the dense
    coefficients ``cont`` (5, NSTATE). Returns the scaled error norm."""
    n = NSTATE
    for i in range(n):
        ytmp[i] = y[i] + h * A21 * k[0, i]
    derivatives(P, SO, SN, SD, PT, PR, AT, CD, KI, t + C2 * h, ytmp, phase, seg, cfg, cda, k[1], diag, prop, atm)
    for i in range(n):
        ytmp[i] = y[i] + h * (A31 * k[0, i] + A32 * k[1, i])
    derivatives(P, SO, SN, SD, PT, PR, AT, CD, KI, t + C3 * h, ytmp, phase, seg, cfg, cda, k[2], diag, prop, atm)
    for i in range(n):
        ytmp[i] = y[i] + h * (A41 * k[0, i] + A42 * k[1, i] + A43 * k[2, i])
    derivatives(P, SO, SN, SD, PT, PR, AT, CD, KI, t + C4 * h, ytmp, phase, seg, cfg, cda, k[3], diag, prop, atm)
    for i in range(n):
        ytmp[i] = y[i] + h * (A51 * k[0, i] + A52 * k[1, i] + A53 * k[2, i] + A54 * k[3, i])
    derivatives(P, SO, SN, SD, PT, PR, AT, CD, KI, t + C5 * h, ytmp, phase, seg, cfg, cda, k[4], diag, prop, atm)
    for i in range(n):
        ytmp[i] = y[i] + h * (A61 * k[0, i] + A62 * k[1, i] + A63 * k[2, i] + A64 * k[3, i] + A65 * k[4, i])
    derivatives(P, SO, SN, SD, PT, PR, AT, CD, KI, t + h, ytmp, phase, seg, cfg, cda, k[5], diag, prop, atm)
    for i in range(n):
        ynew[i] = y[i] + h * (A71 * k[0, i] + A73 * k[2, i] + A74 * k[3, i] + A75 * k[4, i] + A76 * k[5, i])
    derivatives(P, SO, SN, SD, PT, PR, AT, CD, KI, t + h, ynew, phase, seg, cfg, cda, k[6], diag, prop, atm)
    err = 0.0
    for i in range(n):
        e = h * (E1 * k[0, i] + E3 * k[2, i] + E4 * k[3, i] + E5 * k[4, i] + E6 * k[5, i] + E7 * k[6, i])
        sc = atol + rtol * max(abs(y[i]), abs(ynew[i]))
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
def dense(cont, theta, out):
    """State at t + theta h (0 <= theta <= 1) from the dense coefficients."""
    th1 = 1.0 - theta
    for i in range(cont.shape[1]):
        out[i] = cont[0, i] + theta * (cont[1, i] + th1 * (cont[2, i] + theta * (cont[3, i] + th1 * cont[4, i])))
