"""Recovery devices in the phase loops (integrate.py, integrate_body.py): their schedules, the arming at apogee
and the opening, with a device cutting away the one it replaces."""

import numpy as np

from rocketsim_cli.flight.kernel.jit import njit
from rocketsim_cli.flight.kernel.layout import TR_ALTITUDE, TR_APOGEE, TR_CONDITION, TR_DYNQ, TR_MOTOR, TR_TIME

INF = 1e300


@njit
def initial_schedule(dev_trigger, dev_value, dev_delay):
    """Opening times known before the flight (a time or the motor's delay, plus the lag); INF for the others."""
    sched = np.full(dev_trigger.shape[0], INF)
    for d in range(dev_trigger.shape[0]):
        if dev_trigger[d] == TR_TIME or dev_trigger[d] == TR_MOTOR:
            sched[d] = dev_value[d] + dev_delay[d]
    return sched


@njit
def initial_armed(dev_trigger):
    """The devices watched from lift-off: those with a condition (the others are armed at apogee or scheduled)."""
    armed = np.zeros(dev_trigger.shape[0], dtype=np.bool_)
    for d in range(dev_trigger.shape[0]):
        armed[d] = dev_trigger[d] == TR_CONDITION
    return armed


@njit
def at_start(dev_trigger, dev_delay, t, g, nse_fixed, dev_sched, dev_armed):
    """A condition that holds where the flight starts (its event function at or below 0 already) fires there,
    after its lag (strictly: "vz < 0" does not hold at rest): a dropped part's device on "time > 2 s" separated at 4.6 s. The rocket's own are refused on
    the pad before the flight (flight/build_conditions.conditions_at_liftoff)."""
    for d in range(dev_trigger.shape[0]):
        if dev_trigger[d] == TR_CONDITION and dev_armed[d] and g[nse_fixed + d] < 0.0:  # holds strictly
            dev_armed[d] = False
            dev_sched[d] = t + dev_delay[d]


@njit
def at_apogee(dev_trigger, dev_delay, t, dev_sched, dev_armed, dev_done):
    """Apogee: the apogee devices are scheduled after their lag; altitude and dynamic-pressure ones are armed
    (they fire on the way down)."""
    for d in range(dev_trigger.shape[0]):
        if dev_trigger[d] == TR_APOGEE and not dev_done[d]:
            dev_sched[d] = t + dev_delay[d]
        elif dev_trigger[d] == TR_ALTITUDE or dev_trigger[d] == TR_DYNQ:
            dev_armed[d] = True


OPEN_STEPS = 8  # a canopy with an opening time grows in this many equal steps over it


@njit
def open_device(d, dev_cda, dev_replaces, dev_open, dev_frac, dev_sched, t, dev_done, dev_cut, cda):
    """Device d opens at t, or takes its next step of opening: its CdA adds to the open ones' (in OPEN_STEPS equal
    parts over its opening time, dev_open[d] > 0), less the one it replaces (cut away, or never opening) at its
    first step. Returns (the new total CdA, whether this was the first step)."""
    first = dev_frac[d] == 0.0
    if first:
        r = dev_replaces[d]
        if r >= 0 and not dev_cut[r]:
            cda -= dev_cda[r] * dev_frac[r]
            dev_done[r] = True
            dev_cut[r] = True
    part = 1.0 / OPEN_STEPS if dev_open[d] > 0.0 else 1.0
    cda += dev_cda[d] * part
    dev_frac[d] += part
    if dev_frac[d] >= 1.0 - 1e-9:
        dev_frac[d] = 1.0
        dev_done[d] = True
    else:
        dev_sched[d] = t + dev_open[d] / OPEN_STEPS
    return cda, first
