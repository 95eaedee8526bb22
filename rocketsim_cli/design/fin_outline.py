"""A free-form fin's outline: its area, span, mean aerodynamic chord and that chord's position, and the
trapezoid that keeps all four (so Barrowman's CNa, eq. 4.48, and CP, eq. 4.50, of the outline)."""

from __future__ import annotations

import math


def _slice(pts, y):
    """The chord and leading edge of a polygon's cut at height y (never a vertex's): the lengths inside it by the
    even-odd rule (a cut through two lobes of a notched fin counts both, not the notch), and the first crossing."""
    xs = []
    n = len(pts)
    for i in range(n):
        (x1, y1), (x2, y2) = pts[i], pts[(i + 1) % n]
        if (y1 - y) * (y2 - y) < 0:
            xs.append(x1 + (y - y1) * (x2 - x1) / (y2 - y1))
    if len(xs) < 2:
        return 0.0, 0.0
    xs.sort()
    return sum(b - a for a, b in zip(xs[::2], xs[1::2])), xs[0]


def _crossing(pts) -> tuple | None:
    """Two edges of the polygon that cross (not neighbours), or None."""
    n = len(pts)
    edges = [(pts[i], pts[(i + 1) % n]) for i in range(n)]

    def orient(a, b, c):
        v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        return 0 if abs(v) < 1e-18 else (1 if v > 0 else -1)

    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue
            (a, b), (c, d) = edges[i], edges[j]
            if orient(a, b, c) * orient(a, b, d) < 0 and orient(c, d, a) * orient(c, d, b) < 0:
                return i, j
    return None


def outline_moments(pts) -> dict:
    """Area, span, mean aerodynamic chord and its leading edge's x of a fin outline (x aft from the root's
    leading edge, y out from the root): integrals of c(y), c(y)^2 and x_le(y) c(y) over the span, exact for a
    polygon (both linear between its vertices' heights: 2-point Gauss on each interval)."""
    ys = sorted({y for _, y in pts})
    g = 0.5 / math.sqrt(3.0)
    area = c2 = xc = 0.0
    for y0, y1 in zip(ys, ys[1:]):
        h = y1 - y0
        for yq in (0.5 * (y0 + y1) - g * h, 0.5 * (y0 + y1) + g * h):
            c, x_le = _slice(pts, yq)
            area += 0.5 * h * c
            c2 += 0.5 * h * c * c
            xc += 0.5 * h * x_le * c
    span = max(y for _, y in pts)
    return {"area": area, "span": span, "mac": c2 / area if area > 0 else 0.0,
            "mac_le": xc / area if area > 0 else 0.0}


def equivalent_trapezoid(pts) -> dict:
    """The trapezoid (root, tip, span, leading-edge sweep) with a free-form outline's area, span, mean
    aerodynamic chord and that chord's position: Barrowman's CNa (eq. 4.48, through the area and span) and CP
    (eq. 4.50: the MAC's quarter chord) of the outline. ValueError for an outline that is not a fin."""
    low = [p for p in pts if p[1] < -1e-12]
    if low:
        raise ValueError(f"expected the outline's y >= 0 (the root on y = 0, the fin outward), found {list(low[0])}")
    root = [x for x, y in pts if abs(y) < 1e-12]
    if len(root) < 2 or max(root) - min(root) <= 0:
        raise ValueError("expected the outline's root on y = 0 (two points or more there)")
    if abs(min(root)) > 1e-9:
        raise ValueError(f"expected the outline's root leading edge at x = 0, found {min(root):g} m")
    if len(pts) <= 400:
        cross = _crossing(pts)
        if cross is not None:
            i, j = cross
            raise ValueError(f"expected an outline that does not cross itself, found edge {i + 1} "
                             f"({list(pts[i])} to {list(pts[(i + 1) % len(pts)])}) crossing edge {j + 1}")
    m = outline_moments(pts)
    if m["area"] <= 0 or m["span"] <= 0:
        raise ValueError("outline: expected a fin of positive area and span (the points in order around it)")
    s_sum = 2 * m["area"] / m["span"]  # root + tip
    prod = s_sum * s_sum - 1.5 * m["mac"] * s_sum  # root x tip, from MAC = 2/3 (cr^2 + cr ct + ct^2) / (cr + ct)
    if prod < 0:  # a MAC longer than any trapezoid of this area has: the delta comes closest
        cr, ct = s_sum, 0.0
    else:
        disc = max(s_sum * s_sum - 4 * prod, 0.0)
        cr = 0.5 * (s_sum + math.sqrt(disc))
        ct = s_sum - cr
    sweep = 3 * s_sum * m["mac_le"] / (cr + 2 * ct)  # x_mac_le = xt (cr + 2 ct) / (3 (cr + ct))
    return {"root_chord": cr, "tip_chord": ct, "span": m["span"], "sweep_length": sweep, **m}
