"""Table lookups on fixed grids; values are held at the ends (flight/solve.outside_tables names where a flight
left them)."""

import math

from rocketsim_cli.flight.kernel.jit import njit, njit_inline
from rocketsim_cli.flight.kernel.layout import LF_CNA, LF_CNA_X, LF_CNA_X2, NATM, NPROP, P_CM, P_CNA, P_CP, P_DAMP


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
def drag_table(table, mach0, dmach, re0, dre, cfg, mach, re_unit, alpha, by_alpha):
    """CD of configuration cfg at (Mach, log10 Re per metre), or with ``by_alpha`` at (Mach, |alpha|): a table
    against the angle of attack (flags[FL_CD_AOA]; its second axis from 0 in steps of dre radians)."""
    nm = table.shape[1]
    nr = table.shape[2]
    x = (mach - mach0) / dmach
    if by_alpha != 0:
        y = abs(alpha) / dre
    else:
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


@njit_inline
def lift_rows(lift_t, mach0, dmach, cfg, mach, prop):
    """The normal force of configuration cfg at Mach ``mach`` into prop: CNa, the CP (eq. 4.40: the moments'
    sum over the forces') and eq. 3.40's damping sum CNa_i (x_cp,i - x_cm)^2 about the current CM, expanded into
    the three sums. A body's table (zeros, no Mach grid) leaves prop as it is."""
    if dmach <= 0.0:
        return
    n = lift_t.shape[1]
    x = min(max((mach - mach0) / dmach, 0.0), n - 1.000001)
    i = int(x)
    w = x - i
    s0 = lift_t[cfg, i, LF_CNA] + w * (lift_t[cfg, i + 1, LF_CNA] - lift_t[cfg, i, LF_CNA])
    if s0 == 0.0:
        return
    s1 = lift_t[cfg, i, LF_CNA_X] + w * (lift_t[cfg, i + 1, LF_CNA_X] - lift_t[cfg, i, LF_CNA_X])
    s2 = lift_t[cfg, i, LF_CNA_X2] + w * (lift_t[cfg, i + 1, LF_CNA_X2] - lift_t[cfg, i, LF_CNA_X2])
    xcm = prop[P_CM]
    prop[P_CNA] = s0
    prop[P_CP] = s1 / s0
    prop[P_DAMP] = s2 - 2.0 * xcm * s1 + xcm * xcm * s0


@njit_inline
def with_brake(cd, brake_t, mach0, dmach, dep, mach, override):
    """The rocket's CD from its tables' value ``cd`` with the air brake at ``dep``: added, or (override) the brake
    table's value instead, the rocket's whole CD with the brake at that deployment."""
    b = brake_cd(brake_t, mach0, dmach, dep, mach)
    return b if override > 0.0 else cd + b


@njit_inline
def brake_cd(brake_t, mach0, dmach, dep, mach):
    """The air brake's CD at deployment ``dep`` (uniform grid on [0, 1]) and Mach (the drag tables' grid),
    bilinear; 0 for a closed brake whose table says so, and for a model without a brake (one row of zeros)."""
    nd = brake_t.shape[0]
    nm = brake_t.shape[1]
    if nd < 2 or dmach <= 0.0:
        return 0.0
    x = min(max((mach - mach0) / dmach, 0.0), nm - 1.000001)
    u = min(max(dep, 0.0), 1.0) * (nd - 1)
    u = min(u, nd - 1.000001)
    i = int(x)
    j = int(u)
    fx = x - i
    fu = u - j
    return ((brake_t[j, i] * (1 - fx) + brake_t[j, i + 1] * fx) * (1 - fu)
            + (brake_t[j + 1, i] * (1 - fx) + brake_t[j + 1, i + 1] * fx) * fu)
