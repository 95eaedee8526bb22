"""Table lookups on fixed grids; values are held at the ends (callers check ranges where it matters)."""

import math

import numpy as np

from rocketsim_cli.flight.kernel.jit import njit
from rocketsim_cli.flight.kernel.layout import NATM, NPROP, PR_DMACH, PR_DRE, PR_DU, PR_H0, PR_MACH0, PR_RE0


@njit
def segment_props(m, seg, t, out):
    """Linear interpolation of the rocket properties of segment ``seg`` at time t into ``out`` (NPROP,)."""
    off = m.seg_off[seg]
    n = m.seg_n[seg]
    tt = m.prop_t
    if n == 1 or t <= tt[off]:
        for j in range(NPROP):
            out[j] = m.props[off, j]
        return
    if t >= tt[off + n - 1]:
        for j in range(NPROP):
            out[j] = m.props[off + n - 1, j]
        return
    lo = off
    hi = off + n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if tt[mid] <= t:
            lo = mid
        else:
            hi = mid
    w = (t - tt[lo]) / (tt[hi] - tt[lo])
    for j in range(NPROP):
        out[j] = m.props[lo, j] + w * (m.props[hi, j] - m.props[lo, j])


@njit
def atmosphere(m, h, out):
    """Atmosphere and wind at height h above the site into ``out`` (NATM,)."""
    p = m.params
    hh = h if h > 0.0 else 0.0
    u = math.log1p(hh / p[PR_H0]) / p[PR_DU]
    n = m.atm.shape[0]
    i = int(u)
    if i >= n - 1:
        for j in range(NATM):
            out[j] = m.atm[n - 1, j]
        return
    w = u - i
    for j in range(NATM):
        out[j] = m.atm[i, j] + w * (m.atm[i + 1, j] - m.atm[i, j])


@njit
def drag_coefficient(m, cfg, mach, re_unit):
    """Bilinear CD(Mach, log10 Re per metre) of configuration cfg."""
    p = m.params
    table = m.cd
    nm = table.shape[1]
    nr = table.shape[2]
    x = (mach - p[PR_MACH0]) / p[PR_DMACH]
    lr = math.log10(re_unit) if re_unit > 1.0 else 0.0
    y = (lr - p[PR_RE0]) / p[PR_DRE]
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
