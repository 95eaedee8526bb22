"""The pieces both phase loops (integrate.py, integrate_body.py) step with: the step-size control, the Illinois
update that brackets a state event on the dense output, and the sampling of the outputs from it."""

import math

from rocketsim_cli.flight.kernel.jit import njit_inline

FAC_MAX = 5.0  # largest step growth


@njit_inline
def all_finite(y):
    for i in range(y.shape[0]):
        if not math.isfinite(y[i]):
            return False
    return True


@njit_inline
def rejected_step(hstep, err, finite, order):
    """The next try after a rejected step: a fifth of it when the state was not finite."""
    return hstep * (0.2 if not finite else max(0.2, 0.9 * err ** (-1.0 / order)))


@njit_inline
def next_step(h, hstep, err, err_old, order, rejected, cut_by_event):
    """(h, err_old) after an accepted step: the PI controller for the order-5 steps (Gustafsson; exponents
    0.2 - 0.75 beta and beta = 0.04, Hairer's DOPRI5), the elementary one for ROS2 (order 2 with an order-1
    estimate); a step cut short by an event keeps the size the controller had."""
    e = max(err, 1e-10)
    if order > 4.0:
        fac = 0.9 * e ** -0.17 * err_old ** 0.04
    else:
        fac = 0.9 * e ** -0.5
    fac = min(1.0 if rejected else FAC_MAX, max(0.2, fac))
    if cut_by_event:
        return max(h, 1e-6), max(err, 1e-4)
    return hstep * fac, max(err, 1e-4)


@njit_inline
def illinois_theta(a, b, fa, fb):
    """The next point of the Illinois method in [a, b] (regula falsi; the midpoint if the values are equal)."""
    return (a * fb - b * fa) / (fb - fa) if fb != fa else 0.5 * (a + b)


@njit_inline
def illinois_update(theta, fm, a, b, fa, fb, side):
    """The bracket [a, b] of a sign change after the value fm at theta, halving the end value kept twice (the
    Illinois modification). Returns (a, b, fa, fb, side)."""
    if (fm > 0.0) == (fa > 0.0) and fm != 0.0:
        if side == -1:
            fb *= 0.5
        return theta, b, fm, fb, -1
    if side == 1:
        fa *= 0.5
    return a, theta, fa, fm, 1


@njit_inline
def output_theta(next_out, t, hstep):
    """Where in the step [t, t + hstep] the output instant next_out lies."""
    theta = (next_out - t) / hstep if hstep > 0 else 0.0
    return min(max(theta, 0.0), 1.0)


@njit_inline
def next_time_event(tmax, t_segment_end, dev_done, dev_sched):
    """The first of the time limit, the segment's end and the scheduled openings of devices not yet open."""
    t_evt = min(tmax, t_segment_end)
    for d in range(dev_sched.shape[0]):
        if not dev_done[d] and dev_sched[d] < t_evt:
            t_evt = dev_sched[d]
    return t_evt


@njit_inline
def clip_step(t, h, hfix, hmax, t_evt):
    """(the step to try, whether it lands on the time event t_evt): the controller's (or the fixed) step, at most
    hmax, cut to end exactly on the event."""
    hstep = min(hfix if hfix > 0 else h, hmax)
    if t + hstep >= t_evt - 1e-12:
        return max(t_evt - t, 0.0), True
    return hstep, False


LAND_WINDOW = 5.0  # relaxation times above the ground flown at the tighter tolerance under canopies (landing_cap)
G_TAU = 9.80665  # standard gravity, the scale of the relaxation time


@njit_inline
def landing_cap(height, climb, hmax):
    """Under canopies at ``height`` above the ground, sinking at ``-climb``: (the largest step, whether the step
    is in the landing window).

    Far above the ground the descent's ROS2 steps run at a loose tolerance; the landing speed, taken where the
    ground is crossed, depends on the last relaxation times (tau = V / 2g, the vertical drag mode's) before it, in
    the wind's shear near the ground. So the last LAND_WINDOW of them are flown at the tighter tolerance, and a
    step above the window ends at most a hundredth of tau inside it."""
    if climb >= 0.0:
        return hmax, False
    v = -climb
    tau = v / (2.0 * G_TAU)
    to_window = (height - LAND_WINDOW * tau * v) / v
    if to_window <= 0.0:
        return hmax, True
    return min(hmax, to_window + 0.01 * tau), False


@njit_inline
def first_same_as_last(k, g0, g1):
    """After a step that changed nothing discontinuously: its end's derivative and event values start the next."""
    for i in range(k.shape[1]):
        k[0, i] = k[6, i]
    for j in range(g0.shape[0]):
        g0[j] = g1[j]
