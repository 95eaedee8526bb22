"""The 6-DOF equations of motion: a rigid body with time-varying mass and inertia over a flat, spherical or
WGS-84 Earth, rotating or not (attitude: 6dof).

State (layout.JRX ...): position relative to the start point and velocity relative to the Earth, both in the
Earth-fixed frame (ECEF: X to 0 N 0 E, Z to the north pole), the attitude quaternion q (body -> ECEF, scalar
first), and the body's angular rates p, q, r relative to inertial space in body axes (x forward, y right, z
down). In the frame that turns with the Earth at Omega (the exact equivalent of an inertial formulation):

    r' = v                                      v' = g(r) + C(q) F_b / m - 2 Omega x v - Omega x (Omega x r)
    q' = 1/2 q (x) (0, w - C^T Omega)           I w' = M_b - w x (I w)        (Euler's equations, principal axes)

with g the gravitation of geodesy.gravitation, F_b the aerodynamic and thrust forces and M_b the aerodynamic
moments about the CM, in body axes. The air moves with the Earth plus the wind (east and north at the geodetic
height above the site): the air speed is v - w_wind. On a flat Earth the frame is the site's east/north/up plane
and the Earth does not turn. (The velocity relative to the Earth keeps the error control on the flight's own
speeds, and a rocket hanging under its canopy is at rest in this frame, not on a 465 m/s circle.)

Rigid-body aerodynamics (AERO_COEFFICIENTS, the bodies of NASA's check-cases): with qbar = rho V^2 / 2 and the
reference area S, drag D = qbar S CD(alpha_t) along the air speed, lift L = qbar S CL(alpha) normal to it in the
plane of symmetry, side force Y = qbar S CY(beta) along the body y axis; moments about the moment reference point (P_XREF from the nose; moved to the CM, P_CM)
L = qbar S b Clp p b/2V, M = qbar S c (Cm(alpha) + Cmq q c/2V), N = qbar S b (Cn(beta) + Cnr r b/2V), with the
rates relative to the air (FL_DAMP_AIR) or to inertial space, and V no less than PR_VMIN_DAMP in the rate terms.
Thrust acts along the body x axis through the CM.

Rocket aerodynamics (AERO_ROCKET, a rocket of parts): the axial force -qbar A CD(Mach, Re) cos(alpha_t) (the drag
tables, with the induced k alpha_t^2 of eq. 4.55) along the body axis; the normal force qbar A CNa sin(alpha_t) (eq. 4.29 ff.)
against the air speed's lateral part, at the CP (eq. 3.38 as a moment about the CM); pitch and yaw damping
(C_md of eq. 3.40 with the jet damping of eq. 3.43, and the inertia's rate as in eq. 3.47) on the rates relative
to the air; roll from the fins' cant, qbar times P_ROLL_F, against the roll damping rho V p P_ROLL_D / 2.

Phases: on the rail (PH_RAIL) the body axis stays on the rail, which turns with the Earth, and the rocket slides
along it under the thrust, the axial aerodynamic force and the rail-wise parts of gravitation and of the
centrifugal acceleration (eq. 3.35 on the real Earth); under canopies (PH_DESCENT) it is a point mass with the
drag 1/2 rho |u| CdA u of section 4.5.3 and an attitude held where it was.
"""

import math

from rocketsim_cli.flight.kernel.diagnostics import (
    D_AOA, D_BETA, D_FX, D_FY, D_FZ, D_H, D_ML, D_MM, D_MN, D_PRES, D_SOUND, D_TEMP, D_UX, D_UY, D_UZ,
    write_common,
)
from rocketsim_cli.flight.kernel.geodesy import gravitation, height_and_axes
from rocketsim_cli.flight.kernel.interp import atmosphere_rows, drag_table, lift_rows, segment_rows, with_brake
from rocketsim_cli.flight.kernel.jit import njit, njit_inline
from rocketsim_cli.flight.kernel.layout import (
    AERO_ROCKET, A_MU, A_P, A_RHO, A_SOUND, A_T, A_WE, A_WN, C_CD, C_CL, C_CM, C_CN, C_CY, FL_AERO, FL_CD_AOA, FL_DAMP_AIR,
    FL_EARTH, FL_GRAVITY, IBRK as JBRK, JP, JQ, JQ0, JQ1, JQ2, JQ3, JR, JRX, JRY, JRZ, JVX, JVY, JVZ, LF_KIND, NSTATE, PH_DESCENT,
    PH_RAIL, PR_ANG0, PR_BRK_OVERRIDE, PR_A_EARTH, PR_CHORD, PR_CLP, PR_CMQ, PR_CNR, PR_DANG, PR_DMACH, PR_DRE, PR_DU, PR_E2, PR_EL_X,
    PR_EL_Y, PR_EL_Z, PR_GROUND_H, PR_H0, PR_J2, PR_MACH0, PR_MU, PR_OMEGA, PR_ORIGIN_X, PR_ORIGIN_Y, PR_ORIGIN_Z,
    PR_RE0, PR_SPAN, PR_VMIN_DAMP, P_AREF, P_CM, P_CNA, P_CP, P_DAMP, P_IDOT, P_INERTIA, P_IXX, P_IZZ, P_MASS, P_MDOT,
    P_ROLL_D, P_ROLL_F, P_THRUST, P_TOY, P_TOZ, P_TY, P_TZ, P_XNOZ, P_XREF,
)



@njit_inline
def coefficient(table, col, ang0, dang, x):
    """Linear interpolation in a column of the coefficient table, holding the end values outside the grid."""
    n = table.shape[0]
    u = (x - ang0) / dang if dang > 0.0 else 0.0
    if u <= 0.0 or n == 1:
        return table[0, col]
    if u >= n - 1:
        return table[n - 1, col]
    i = int(u)
    w = u - i
    return table[i, col] + w * (table[i + 1, col] - table[i, col])


@njit_inline
def attitude_matrix(y):
    """C (body -> Earth-fixed) of the quaternion in y, normalised on the way (its length drifts with the integration)."""
    q0, q1, q2, q3 = y[JQ0], y[JQ1], y[JQ2], y[JQ3]
    n2 = q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3
    s = 1.0 / n2 if n2 > 0.0 else 1.0
    return ((q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3) * s, 2.0 * (q1 * q2 - q0 * q3) * s, 2.0 * (q1 * q3 + q0 * q2) * s,
            2.0 * (q1 * q2 + q0 * q3) * s, (q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3) * s, 2.0 * (q2 * q3 - q0 * q1) * s,
            2.0 * (q1 * q3 - q0 * q2) * s, 2.0 * (q2 * q3 + q0 * q1) * s, (q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3) * s)


@njit_inline
def position(p, y):
    """The Earth-fixed position of y."""
    return p[PR_ORIGIN_X] + y[JRX], p[PR_ORIGIN_Y] + y[JRY], p[PR_ORIGIN_Z] + y[JRZ]


@njit_inline
def body_derivatives(p, fl, seg_off, seg_n, seg_dt, prop_t, props, atm_t, cd_t, lift_t, brake_t, aero, t, y, phase, seg, cfg, cda,
                     dy, diag, prop, atm):
    """dy/dt of the 6-DOF state y in ``phase``; diagnostics into ``diag`` (NDIAG6). ``prop`` and ``atm`` are work
    arrays; cd_t and lift_t the drag tables of a rocket, cfg the segment's row of them, cda the open canopies'."""
    segment_rows(seg_off, seg_n, seg_dt, prop_t, props, seg, t, prop)
    earth = fl[FL_EARTH]
    rx, ry, rz = position(p, y)
    h, nx, ny, nz, ex, ey, ez, dx, dy_, dz = height_and_axes(earth, p[PR_A_EARTH], p[PR_E2], rx, ry, rz)
    atmosphere_rows(atm_t, p[PR_H0], p[PR_DU], h - p[PR_GROUND_H], atm)
    rho = atm[A_RHO]
    om = p[PR_OMEGA]
    # the air speed: the velocity relative to the Earth less the wind (east and north)
    we, wn = atm[A_WE], atm[A_WN]
    vx, vy, vz = y[JVX], y[JVY], y[JVZ]
    ux = vx - we * ex - wn * nx
    uy = vy - we * ey - wn * ny
    uz = vz - we * ez - wn * nz
    sref = prop[P_AREF]
    sound = atm[A_SOUND]
    thrust = prop[P_THRUST]
    mass = prop[P_MASS]
    gx, gy, gz = gravitation(fl[FL_GRAVITY], earth, p[PR_MU], p[PR_A_EARTH], p[PR_J2], rx, ry, rz, h, dx, dy_,
                             dz)
    # the frame's accelerations: centrifugal -Omega x (Omega x r) and Coriolis -2 Omega x v (Omega along Z)
    cfx, cfy = om * om * rx, om * om * ry
    cox, coy = 2.0 * om * vy, -2.0 * om * vx
    dy[JRX] = vx
    dy[JRY] = vy
    dy[JRZ] = vz
    for i in range(JQ0, NSTATE):
        dy[i] = 0.0
    vair = math.sqrt(ux * ux + uy * uy + uz * uz)
    qbar = 0.5 * rho * vair * vair
    mach = vair / sound if sound > 0.0 else 0.0
    re_unit = rho * vair / atm[A_MU] if atm[A_MU] > 0.0 else 0.0
    lift_rows(lift_t, p[PR_MACH0], p[PR_DMACH], cfg, mach, prop)  # a rocket's CNa, CP and damping at this Mach
    fx = fy = fz = ml = mm = mn = alpha = beta = alpha_t = 0.0
    if phase == PH_DESCENT:
        # under canopies a point mass with the attitude held (its derivatives stay 0)
        kd = 0.5 * rho * vair * cda / mass  # section 4.5.3: D = 1/2 rho |u| CdA u
        ax = gx - kd * ux + cfx + cox
        ay = gy - kd * uy + cfy + coy
        az = gz - kd * uz
        drag = kd * mass * vair
        cd = cda / sref
        fxt = -drag
    else:
        c11, c12, c13, c21, c22, c23, c31, c32, c33 = attitude_matrix(y)
        # in body axes (C^T u)
        ub = c11 * ux + c21 * uy + c31 * uz
        vb = c12 * ux + c22 * uy + c32 * uz
        wb = c13 * ux + c23 * uy + c33 * uz
        if vair > 0.0:
            alpha = math.atan2(wb, ub)
            beta = math.asin(max(-1.0, min(1.0, vb / vair)))
            alpha_t = math.atan2(math.sqrt(vb * vb + wb * wb), ub)
        # body rates, and those relative to the air (the Earth's rate, C^T (0, 0, omega), taken off)
        pr, qr, rr = y[JP], y[JQ], y[JR]
        pe, qe, re_ = pr - c31 * om, qr - c32 * om, rr - c33 * om  # relative to the Earth (the attitude's rates)
        pd, qd, rd = pr, qr, rr
        if fl[FL_DAMP_AIR] == 1:
            pd, qd, rd = pe, qe, re_
        ty = tz = 0.0  # the thrust across the axis (a misaligned motor)
        if fl[FL_AERO] == AERO_ROCKET:
            cd = (with_brake(drag_table(cd_t, p[PR_MACH0], p[PR_DMACH], p[PR_RE0], p[PR_DRE], cfg, mach, re_unit,
                                        alpha_t if phase != PH_RAIL else 0.0, fl[FL_CD_AOA]),
                             brake_t, p[PR_MACH0], p[PR_DMACH], y[JBRK], mach, p[PR_BRK_OVERRIDE])  # the air brake's
                  + lift_t[cfg, 0, LF_KIND] * alpha_t * alpha_t)  # eq. 4.55 as k alpha^2
            drag = qbar * sref * cd
            # the axial force against the air speed's axial part: cos(alpha_t) on the drag tables' CD, so that a
            # rocket falling tail first is braked, not pushed (CD along -x at every angle would drive it)
            fx = -drag * ub / vair if vair > 0.0 else 0.0
            kn = -qbar * sref * prop[P_CNA] / vair if vair > 0.0 else 0.0  # |(vb, wb)| / V = sin(alpha_t)
            fy = kn * vb
            fz = kn * wb
            arm = prop[P_CP] - prop[P_CM]  # the CP behind the CM (eq. 3.38)
            lever = prop[P_XNOZ] - prop[P_CM]
            c_md = (0.5 * rho * vair * sref * prop[P_DAMP] + prop[P_MDOT] * lever * lever  # eq. 3.40, 3.43
                    + prop[P_IDOT])  # the inertia's rate, as in eq. 3.47
            ml = qbar * prop[P_ROLL_F] - 0.5 * rho * vair * prop[P_ROLL_D] * pd
            mm = arm * fz - c_md * qd
            mn = -arm * fy - c_md * rd
            # a misaligned or offset thrust line: its lateral part at the nozzle, lever behind the CM, and the
            # axial thrust's moment about the offset (r x F with r = (-lever, o_y, o_z))
            ty, tz = prop[P_TY], prop[P_TZ]
            mm += lever * tz + prop[P_TOZ]
            mn += -lever * ty - prop[P_TOY]
        else:
            ang0, dang = p[PR_ANG0], p[PR_DANG]
            cd = coefficient(aero, C_CD, ang0, dang, alpha_t)
            cl = coefficient(aero, C_CL, ang0, dang, alpha)
            cy = coefficient(aero, C_CY, ang0, dang, beta)
            cm = coefficient(aero, C_CM, ang0, dang, alpha)
            cn = coefficient(aero, C_CN, ang0, dang, beta)
            drag = qbar * sref * cd
            lift = qbar * sref * cl
            side = qbar * sref * cy
            ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
            # into body axes: the drag along the air speed (cos a cos b, sin b, sin a cos b), the lift normal to it
            # in the plane of symmetry (sin a, 0, -cos a), the side force along body y (the DAVE-ML convention)
            fx = -drag * ca * cb + lift * sa
            fy = -drag * sb + side
            fz = -drag * sa * cb - lift * ca
            span, chord = p[PR_SPAN], p[PR_CHORD]
            vd = max(vair, p[PR_VMIN_DAMP])
            k2v = 0.5 / vd if vd > 0.0 else 0.0  # qbar carries V^2: the rate terms vanish with the air speed
            ml = qbar * sref * span * p[PR_CLP] * pd * span * k2v
            mm = qbar * sref * chord * (cm + p[PR_CMQ] * qd * chord * k2v)
            mn = qbar * sref * span * (cn + p[PR_CNR] * rd * span * k2v)
            # the moment reference point is dx_ref = x_cm - x_ref ahead of the CM on the body axis: r x F
            dref = prop[P_CM] - prop[P_XREF]
            mm -= dref * fz
            mn += dref * fy
        fxt = fx + thrust
        if phase == PH_RAIL:
            # along the rail, fixed to the Earth: the Coriolis acceleration is across it (the rail takes it)
            lx, ly, lz = p[PR_EL_X], p[PR_EL_Y], p[PR_EL_Z]
            along = fxt / mass + (gx + cfx) * lx + (gy + cfy) * ly + gz * lz  # eq. 3.35 along the rail
            if along < 0.0 and y[JRX] * lx + y[JRY] * ly + y[JRZ] * lz <= 0.0:
                along = 0.0  # the pad holds the rocket until the thrust exceeds its weight along the rail
            ax = along * lx
            ay = along * ly
            az = along * lz
            fy = fz = ml = mm = mn = alpha = beta = alpha_t = 0.0  # the rail holds the axis
        else:
            q0, q1, q2, q3 = y[JQ0], y[JQ1], y[JQ2], y[JQ3]
            dy[JQ0] = 0.5 * (-q1 * pe - q2 * qe - q3 * re_)
            dy[JQ1] = 0.5 * (q0 * pe + q2 * re_ - q3 * qe)
            dy[JQ2] = 0.5 * (q0 * qe - q1 * re_ + q3 * pe)
            dy[JQ3] = 0.5 * (q0 * re_ + q1 * qe - q2 * pe)
            fyt, fzt = fy + ty, fz + tz
            ax = gx + (c11 * fxt + c12 * fyt + c13 * fzt) / mass + cfx + cox
            ay = gy + (c21 * fxt + c22 * fyt + c23 * fzt) / mass + cfy + coy
            az = gz + (c31 * fxt + c32 * fyt + c33 * fzt) / mass
            # rotation: Euler's equations in principal axes
            ixx, iyy, izz = prop[P_IXX], prop[P_INERTIA], prop[P_IZZ]
            dy[JP] = (ml - (izz - iyy) * qr * rr) / ixx
            dy[JQ] = (mm - (ixx - izz) * rr * pr) / iyy
            dy[JR] = (mn - (iyy - ixx) * pr * qr) / izz
    dy[JVX] = ax
    dy[JVY] = ay
    dy[JVZ] = az
    # the acceleration relative to the Earth on the local east, north and up axes; along the body axis the specific
    # force (what an accelerometer on it reads)
    write_common(diag, mach, qbar, cd, thrust, drag, rho, we, wn, ax * ex + ay * ey + az * ez,
                 ax * nx + ay * ny + az * nz, -(ax * dx + ay * dy_ + az * dz), fxt / mass, mass, prop[P_CM],
                 prop[P_CP] if fl[FL_AERO] == AERO_ROCKET else prop[P_XREF], vair, math.sqrt(gx * gx + gy * gy + gz * gz), re_unit, sref, prop[P_INERTIA], alpha_t)
    diag[D_FX] = fx
    diag[D_FY] = fy
    diag[D_FZ] = fz
    diag[D_ML] = ml
    diag[D_MM] = mm
    diag[D_MN] = mn
    diag[D_AOA] = alpha
    diag[D_BETA] = beta
    diag[D_H] = h
    diag[D_TEMP] = atm[A_T]
    diag[D_PRES] = atm[A_P]
    diag[D_SOUND] = sound
    diag[D_UX] = ux  # the air speed (the descent's Rosenbrock step linearises the drag in it)
    diag[D_UY] = uy
    diag[D_UZ] = uz


@njit
def body_derivatives_once(p, fl, seg_off, seg_n, seg_dt, prop_t, props, atm_t, cd_t, lift_t, brake_t, aero, t, y, phase, seg, cfg,
                          cda, dy, diag, prop, atm):
    """`body_derivatives` as a function of its own, for the call sites off the step loop."""
    body_derivatives(p, fl, seg_off, seg_n, seg_dt, prop_t, props, atm_t, cd_t, lift_t, brake_t, aero, t, y, phase, seg, cfg, cda,
                     dy, diag, prop, atm)


@njit
def height_and_climb(p, fl, t, y):
    """Geodetic height of the state and its rate (the velocity along the local up)."""
    rx, ry, rz = position(p, y)
    h, nx, ny, nz, ex, ey, ez, dx, dy, dz = height_and_axes(fl[FL_EARTH], p[PR_A_EARTH], p[PR_E2], rx, ry, rz)
    return h, -(y[JVX] * dx + y[JVY] * dy + y[JVZ] * dz)


@njit
def rail_travel(p, t, y):
    """Distance travelled along the rail (from the start point) and the speed along it."""
    lx, ly, lz = p[PR_EL_X], p[PR_EL_Y], p[PR_EL_Z]
    return y[JRX] * lx + y[JRY] * ly + y[JRZ] * lz, y[JVX] * lx + y[JVY] * ly + y[JVZ] * lz


@njit
def nose_into_gust(p, fl, y, gust_e, gust_n, atm_t, atm):
    """Section 5.4.1 in 6-DOF, as the other attitude models read it: a gust (east, north) turns the body axis onto
    the air speed with the gust added, by the shortest rotation (the roll is kept), and stops the pitch and yaw
    relative to the Earth; the restoring moment then turns the rocket back onto the air speed without it, from the
    angle of eq. 2.2."""
    rx, ry, rz = position(p, y)
    h, nx, ny, nz, ex, ey, ez, dx, dy, dz = height_and_axes(fl[FL_EARTH], p[PR_A_EARTH], p[PR_E2], rx, ry, rz)
    atmosphere_rows(atm_t, p[PR_H0], p[PR_DU], h - p[PR_GROUND_H], atm)
    we, wn = atm[A_WE] + gust_e, atm[A_WN] + gust_n
    ux = y[JVX] - we * ex - wn * nx
    uy = y[JVY] - we * ey - wn * ny
    uz = y[JVZ] - we * ez - wn * nz
    un = math.sqrt(ux * ux + uy * uy + uz * uz)
    c11, c12, c13, c21, c22, c23, c31, c32, c33 = attitude_matrix(y)
    cth = (c11 * ux + c21 * uy + c31 * uz) / un if un > 0.0 else 1.0
    w = math.sqrt(max(0.5 * (1.0 + cth), 0.0))  # cos(theta / 2) of the turn from the body axis onto u
    if w < 1e-6:
        return  # an air speed from behind: no shortest turn
    # the rotation's quaternion (cos theta/2, sin theta/2 k) with k along axis x u: (axis x u / |u|) / (2 cos theta/2)
    s = 0.5 / (w * un)
    r1 = (c21 * uz - c31 * uy) * s
    r2 = (c31 * ux - c11 * uz) * s
    r3 = (c11 * uy - c21 * ux) * s
    q0, q1, q2, q3 = y[JQ0], y[JQ1], y[JQ2], y[JQ3]
    y[JQ0] = w * q0 - r1 * q1 - r2 * q2 - r3 * q3  # r (x) q: turned in the Earth-fixed frame
    y[JQ1] = w * q1 + r1 * q0 + r2 * q3 - r3 * q2
    y[JQ2] = w * q2 - r1 * q3 + r2 * q0 + r3 * q1
    y[JQ3] = w * q3 + r1 * q2 - r2 * q1 + r3 * q0
    c11, c12, c13, c21, c22, c23, c31, c32, c33 = attitude_matrix(y)
    om = p[PR_OMEGA]
    y[JQ] = c32 * om  # at rest in pitch and yaw relative to the Earth: the inertial rates are the Earth's
    y[JR] = c33 * om
