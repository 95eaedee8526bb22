"""Named indices of the state vector, property columns, parameters, phases, events and status codes."""

from typing import NamedTuple

import numpy as np

# state y
# east, north, up [m]; velocities [m/s]; alpha [rad] and alpha-dot of the thesis's oscillator (eq. 3.47);
# the body axis (a direction, ENU) and its angular velocity [rad/s] of the pitch model
IX, IY, IZ, IVX, IVY, IVZ, IA, IAD, IBX, IBY, IBZ, IWX, IWY, IWZ = range(14)
# both layouts end with the air brake's deployment (0 closed, 1 open; its derivative is 0: it changes only at the
# brake's sampling instants, flight/kernel/air_brake.py)
IBRK = 14
NSTATE = 15
# the same vector in 6-DOF (attitude: 6dof, flight/kernel/rigid_body.py): position relative to the start point and
# velocity relative to the Earth, both in the Earth-fixed frame (ECEF); the attitude quaternion body -> ECEF
# (scalar first); the body's angular rates relative to inertial space, in body axes (x forward along the rocket,
# y right, z down); component 13 is unused, 14 is IBRK
JRX, JRY, JRZ, JVX, JVY, JVZ, JQ0, JQ1, JQ2, JQ3, JP, JQ, JR = range(13)

# attitude models (flags[FL_ATTITUDE])
ATT_NONE, ATT_THESIS, ATT_PITCH, ATT_6DOF = 0, 1, 2, 3

# 6-DOF Earth shapes (flags[FL_EARTH]) and gravity models (flags[FL_GRAVITY])
EARTH_FLAT, EARTH_SPHERE, EARTH_WGS84 = 0, 1, 2
GRAV_CONSTANT, GRAV_INVERSE_SQUARE, GRAV_J2 = 0, 1, 2
# 6-DOF aerodynamics (flags[FL_AERO]): the rocket's tables (drag, CNa at the CP, damping) or a rigid body's
# coefficients (CD, CL, CY, Cm, Cn against angles, damping derivatives Clp, Cmq, Cnr; NASA's check-cases)
AERO_ROCKET, AERO_COEFFICIENTS = 0, 1
# columns of the coefficient table (KernelModel.aero) against a uniform angle grid [rad]: CD against the total
# angle of attack, CL and Cm against alpha, CY and Cn against beta
C_CD, C_CL, C_CY, C_CM, C_CN = range(5)
NAERO = 5

# rocket property columns, tabulated against time per segment
# (P_INERTIA is the transverse inertia about the CM; 6-DOF adds the axial one, P_IXX, and a second transverse one,
# P_IZZ, equal to P_INERTIA for a rocket; P_XREF is the point aerodynamic moments are given about, from the nose;
# P_ROLL_F and P_ROLL_D the fins' roll forcing over the dynamic pressure [m^3] and roll damping integral [m^4])
# P_TY, P_TZ: a misaligned thrust's parts along body y and z [N]; P_TOY, P_TOZ: the axial thrust times the thrust
# line's lateral offset along y and z [N m] (6dof)
(P_MASS, P_CM, P_INERTIA, P_IDOT, P_THRUST, P_MDOT, P_CNA, P_CP, P_DAMP, P_XNOZ, P_AREF, P_IXX, P_IZZ, P_XREF,
 P_ROLL_F, P_ROLL_D, P_TY, P_TZ, P_TOY, P_TOZ) = range(20)
NPROP = 20

# per configuration and Mach number (the drag tables' grid): the induced-drag factor k of eq. 4.55, and the sums
# over the parts of CNa_i, CNa_i x_cp,i and CNa_i x_cp,i^2 on the reference area (design/assembly.Configuration)
LF_KIND, LF_CNA, LF_CNA_X, LF_CNA_X2 = range(4)
NLIFT = 4

# atmosphere columns against u = ln(1 + h/H0)
A_T, A_P, A_RHO, A_SOUND, A_MU, A_WE, A_WN = range(7)
NATM = 7

# scalar parameters
(PR_RAIL_LEN, PR_EL_X, PR_EL_Y, PR_EL_Z, PR_OMX, PR_OMY, PR_OMZ, PR_R0, PR_MU, PR_Z0, PR_H0, PR_DU, PR_MACH0,
 PR_DMACH, PR_RE0, PR_DRE, PR_RTOL, PR_ATOL, PR_HMAX, PR_HFIX, PR_TMAX, PR_OUTDT, PR_T0, PR_ELEV, PR_FRAME_Z,
 # 6-DOF: the start point in ECI, the ground, the body's reference lengths and damping derivatives
 PR_OMEGA, PR_A_EARTH, PR_E2, PR_J2, PR_ORIGIN_X, PR_ORIGIN_Y, PR_ORIGIN_Z, PR_GROUND_H, PR_SPAN, PR_CHORD, PR_CLP,
 PR_CMQ, PR_CNR, PR_ANG0, PR_DANG, PR_VMIN_DAMP,
 # 6-DOF: the launch site (Earth-fixed position, its north and east axes) the outputs' east/north/up refer to
 PR_SITE_X, PR_SITE_Y, PR_SITE_Z, PR_SITE_NX, PR_SITE_NY, PR_SITE_NZ, PR_SITE_EX, PR_SITE_EY, PR_SITE_EZ,
 # the air brake (flight/kernel/air_brake.py): its mode (BRK_*), sampling period [s], largest change of the
 # deployment per sample, the target apogee above the ground [m], the first sampling instant [s] and whether its
 # table is the rocket's whole CD (1) or added to the rocket's (0)
 PR_BRK_MODE, PR_BRK_DT, PR_BRK_STEP, PR_BRK_TARGET, PR_BRK_T0, PR_BRK_OVERRIDE) = range(56)
NPARAM = 56

# air-brake modes (params[PR_BRK_MODE]): none, a schedule against time or altitude, the apogee controller
BRK_NONE, BRK_TIME, BRK_ALTITUDE, BRK_APOGEE, BRK_PYTHON = 0, 1, 2, 3, 4  # PYTHON: a user's function

# the model's switches (KernelModel.flags, int64): the attitude model (ATT_*), the Earth (EARTH_*; the 3-DOF models
# fly on the tangent plane whatever it says), gravity (GRAV_*), the Earth's rotation (0 or 1), a 6-DOF body's
# aerodynamics (AERO_*) and whether its damping acts on the rates relative to the air (1) or to inertial space (0)
FL_ATTITUDE, FL_EARTH, FL_GRAVITY, FL_ROTATION, FL_AERO, FL_DAMP_AIR, FL_CD_AOA = range(7)
NFLAG = 7
# FL_CD_AOA = 1: the drag tables' second axis is the angle of attack (0 to PR_DRE x (nre - 1) rad), not log10 Re

# phases
PH_RAIL, PH_FREE, PH_DESCENT, PH_ALIGNED = 1, 2, 3, 5  # ALIGNED: free flight, axis on the air speed

# device triggers (TR_CONDITION: dev_value is the start row of the device's program in KernelModel.cond)
TR_APOGEE, TR_ALTITUDE, TR_DYNQ, TR_TIME, TR_MOTOR, TR_CONDITION = range(6)

# a condition's program (flight/kernel/conditions.py): rows (operation, quantity, value) in postfix order
OP_END, OP_ABOVE, OP_BELOW, OP_AND, OP_OR, OP_NOT = range(6)
# the flight quantities a condition reads (config/conditions.QUANTITIES, in that order)
Q_TIME, Q_ALTITUDE, Q_VZ, Q_SPEED, Q_AIR_SPEED, Q_MACH, Q_DYNQ, Q_EAST, Q_NORTH = range(9)
NQ = 9

# event kinds in the log
EV_LIFTOFF, EV_RAIL_EXIT, EV_APOGEE, EV_DEPLOY, EV_LANDING, EV_SEGMENT, EV_GUST, EV_MAXTIME = range(8)

# status
(ST_LANDED, ST_MAX_TIME, ST_STEP_TOO_SMALL, ST_RAIL_STALL, ST_BUFFER_FULL, ST_NOT_FINITE,
 ST_TOO_MANY_STEPS, ST_PAUSED) = range(8)  # PAUSED: at a sampling instant of a Python controller (kernel/pause.py)
MAX_STEPS = 2_000_000  # the kernel's guard against a flight that would not end (a few seconds of steps)
STATUS_TEXT = {
    ST_LANDED: "landed",
    ST_MAX_TIME: "the maximum simulation time was reached before landing",
    ST_STEP_TOO_SMALL: "the step size fell below 1e-12 s (the equations became stiff or singular)",
    ST_RAIL_STALL: "the rocket stopped on the rail and slid back: the motor does not lift it off the rail",
    ST_BUFFER_FULL: "the output buffer was full",
    ST_NOT_FINITE: "the state became NaN or infinite",
    ST_TOO_MANY_STEPS: f"the solver took {MAX_STEPS:,} steps without finishing (equations too stiff or chattering)",
    ST_PAUSED: "paused for the air brake's controller",
}


class KernelModel(NamedTuple):
    """Everything the kernel reads, as flat arrays (built by flight/build.py)."""

    params: np.ndarray  # (NPARAM,)
    flags: np.ndarray  # int64 (NFLAG,)
    seg_t0: np.ndarray  # (nseg,)
    seg_t1: np.ndarray
    seg_off: np.ndarray  # int64 offsets into prop rows
    seg_n: np.ndarray  # int64 row counts
    seg_cfg: np.ndarray  # int64 drag configuration index
    seg_dt: np.ndarray  # uniform row spacing of each segment [s]
    prop_t: np.ndarray  # (nrows,) time of each row
    props: np.ndarray  # (nrows, NPROP)
    cd: np.ndarray  # (ncfg, nmach, nre)
    lift: np.ndarray  # (ncfg, nmach, NLIFT) induced-drag factor and normal-force sums per configuration (LF_*)
    atm: np.ndarray  # (natm_rows, NATM)
    dev_trigger: np.ndarray  # int64 (ndev,)
    dev_value: np.ndarray
    dev_delay: np.ndarray
    dev_cda: np.ndarray
    dev_replaces: np.ndarray  # int64 (ndev,): the device each one cuts away when it opens, or -1
    dev_open: np.ndarray  # (ndev,) opening time [s]: the CdA grows in devices.OPEN_STEPS steps over it (0: at once)
    gust_t: np.ndarray  # (ngust,)
    gust_e: np.ndarray
    gust_n: np.ndarray
    aero: np.ndarray  # (nangle, NAERO) a rigid body's coefficients in 6-DOF (one row of zeros otherwise)
    brake: np.ndarray  # (ndep, nmach) the air brake's CD on the rocket's reference area against deployment (uniform
    #                    in [0, 1]) and the drag tables' Mach grid (one row of zeros without a brake)
    brake_sched: np.ndarray  # (n, 2) a schedule's (time or altitude, deployment) rows (one row otherwise)
    cond: np.ndarray  # (n, 3) the devices' condition programs (OP_*, Q_*, value) rows, each ending with OP_END
