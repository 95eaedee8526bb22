"""Table lookups on fixed grids; values are held at the ends (flight/solve.outside_tables names where a flight
left them)."""

import math

from rocketsim_cli.flight.kernel.jit import njit
from rocketsim_cli.flight.kernel.layout import NATM, NPROP


@njit
def segment_rows(seg_off, seg_n, seg_dt, prop_t, props, seg, t, out):
    """Rows are uniform in time within a segment; values are held outside it. (Arrays, not the model tuple:
    numba passes a tuple of arrays by value, which costs more than the lookup.)"""
    off = seg_off[seg]
    n = seg_n[seg]
    u = (t - prop_t[off]) / seg_dt[seg]
    if n == 1 or u <= 0.0:
        for j in range(NPROP):
            out[j] = props[off, j]
        return
    if u >= n - 1:
        for j in range(NPROP):
            out[j] = props[off + n - 1, j]
        return
    i = int(u)
    w = u - i
    lo = off + i
    for j in range(NPROP):
        a = props[lo, j]
        out[j] = a + w * (props[lo + 1, j] - a)


@njit
def atmosphere_rows(atm, h0, du, h, out):
    hh = h if h > 0.0 else 0.0
    u = math.log1p(hh / h0) / du
    n = atm.shape[0]
    i = int(u)
    if i >= n - 1:
        for j in range(NATM):
            out[j] = atm[n - 1, j]
        return
    w = u - i
    for j in range(NATM):
        a = atm[i, j]
        out[j] = a + w * (atm[i + 1, j] - a)


@njit
def drag_table(table, mach0, dmach, re0, dre, cfg, mach, re_unit):
    nm = table.shape[1]
    nr = table.shape[2]
    x = (mach - mach0) / dmach
    lr = math.log10(re_unit) if re_unit > 1.0 else 0.0
    y = (lr - re0) / dre
    x = min(max(x, 0.0), nm - 1.000001)
    y = min(max(y, 0.0), nr - 1.000001)
    i = int(x)
    j = int(y)
    fx = x - i
    fy = y - j
    c00 = table[cfg, i, j]
    c10 = table[cfg, i + 1, j]
    c01 = table[cfg, i, j + 1]
    c11 = table[cfg, i + 1, j + 1]
    return (c00 * (1 - fx) * (1 - fy) + c10 * fx * (1 - fy) + c01 * (1 - fx) * fy + c11 * fx * fy)
