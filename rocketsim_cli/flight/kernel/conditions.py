"""A recovery device's condition on the flight state (deploy: {when: ...}) as an event function: the condition's
margin, positive where it holds, from its postfix program (flight/build_conditions.py writes it from the tree of
config/conditions.py).

A comparison's margin is how far the quantity is past its value (above: q - v; below: v - q), `and` the smaller of
two margins, `or` the larger, `not` the margin's negative: continuous in the state, so the instant the condition
starts to hold is located on the dense output like any other state event.
"""

import math

import numpy as np

from rocketsim_cli.flight.kernel.interp import atmosphere_rows
from rocketsim_cli.flight.kernel.jit import njit
from rocketsim_cli.flight.kernel.layout import (
    A_RHO, A_SOUND, A_WE, A_WN, NQ, OP_ABOVE, OP_AND, OP_BELOW, OP_END, OP_NOT, OP_OR, PR_DU, PR_H0, Q_AIR_SPEED,
    Q_ALTITUDE, Q_DYNQ, Q_EAST, Q_MACH, Q_NORTH, Q_SPEED, Q_TIME, Q_VZ,
)

STACK = 64


@njit
def quantities(p, atm_t, t, east, north, z, ve, vn, vz, atm):
    """The flight quantities (Q_*) of a state on the site's axes: height above the ground, velocity east/north/up."""
    q = np.empty(NQ)
    atmosphere_rows(atm_t, p[PR_H0], p[PR_DU], z, atm)
    ux, uy = ve - atm[A_WE], vn - atm[A_WN]
    vair = math.sqrt(ux * ux + uy * uy + vz * vz)
    q[Q_TIME] = t
    q[Q_ALTITUDE] = z
    q[Q_VZ] = vz
    q[Q_SPEED] = math.sqrt(ve * ve + vn * vn + vz * vz)
    q[Q_AIR_SPEED] = vair
    q[Q_MACH] = vair / atm[A_SOUND] if atm[A_SOUND] > 0.0 else 0.0
    q[Q_DYNQ] = 0.5 * atm[A_RHO] * vair * vair
    q[Q_EAST] = east
    q[Q_NORTH] = north
    return q


@njit
def margin(prog, start, q):
    """The margin of the program starting at row ``start`` for the quantities q."""
    stack = np.empty(STACK)
    n = 0
    i = start
    while i < prog.shape[0]:
        op = int(prog[i, 0])
        if op == OP_END:
            break
        if op == OP_ABOVE:
            stack[n] = q[int(prog[i, 1])] - prog[i, 2]
            n += 1
        elif op == OP_BELOW:
            stack[n] = prog[i, 2] - q[int(prog[i, 1])]
            n += 1
        elif op == OP_NOT:
            stack[n - 1] = -stack[n - 1]
        else:
            b = stack[n - 1]
            a = stack[n - 2]
            n -= 1
            stack[n - 1] = min(a, b) if op == OP_AND else max(a, b)
        i += 1
    return stack[0] if n > 0 else -1.0
