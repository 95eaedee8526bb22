"""The equations of motion (thesis eq. 3.29-3.36, 3.38-3.50): one function for the RHS and the outputs.

Frame: East-North-Up at the launch site, origin on the ground, position = the nose tip (thesis 5.1).
Gravity mu/(R0 + z)^2 (3.34); Earth rotation: Coriolis -2 Omega x v and centripetal -Omega x (Omega x r)
(3.29, 3.31). The frame acceleration a_o = Omega x (Omega x R_o) of eq. 3.29 is kept only along the local
vertical: 'up' is the plumb line of the site (a level rail defines it), whose horizontal component the
centrifugal term is balanced by; keeping it would push every rocket ~1.7 cm/s^2 towards the equator.
"""

import math

from rocketsim_cli.constants import G0_MPS2
from rocketsim_cli.flight.kernel.diagnostics import write_common
from rocketsim_cli.flight.kernel.interp import atmosphere_rows, drag_table, lift_rows, segment_rows, with_brake
from rocketsim_cli.flight.kernel.jit import njit, njit_inline
from rocketsim_cli.flight.kernel.layout import (
    ATT_NONE, ATT_PITCH, ATT_THESIS, A_MU, A_RHO, A_SOUND, A_WE, A_WN, FL_ATTITUDE, FL_CD_AOA, FL_GRAVITY, FL_ROTATION,
    GRAV_CONSTANT, IA, IAD, IBRK, IBX, IBY, IBZ, IVX, IVY, IVZ, IWX, IWY, IWZ, IX, IY, IZ, LF_KIND, PH_DESCENT, PH_FREE,
    PH_RAIL, PR_BRK_OVERRIDE, PR_DMACH, PR_DRE, PR_DU, PR_EL_X, PR_EL_Y, PR_EL_Z, PR_FRAME_Z, PR_H0, PR_MACH0, PR_MU, PR_OMX, PR_OMY,
    PR_OMZ, PR_R0, PR_RE0, PR_Z0, P_AREF, P_CM, P_CNA, P_CP, P_DAMP, P_IDOT, P_INERTIA, P_MASS, P_MDOT, P_THRUST,
    P_XNOZ,
)

# the diagnostics written next to the derivatives (their layout: diagnostics.py, read by flight/solve.py)


@njit_inline
def axis_angle(y, ux, uy, uz, vair):
    """Angle of attack: between the body axis of y and the air speed (ux, uy, uz) of magnitude vair, and the
    axis's unit vector and the air speed's (cos alpha, the normal part of the axis b - cos(alpha) u/|u|)."""
    bx, by, bz = y[IBX], y[IBY], y[IBZ]
    nb = math.sqrt(bx * bx + by * by + bz * bz)
    if nb < 1e-12 or vair < 1e-9:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0
    bx, by, bz = bx / nb, by / nb, bz / nb
    ex, ey, ez = ux / vair, uy / vair, uz / vair
    c = bx * ex + by * ey + bz * ez
    nx, ny, nz = bx - c * ex, by - c * ey, bz - c * ez
    sn = math.sqrt(nx * nx + ny * ny + nz * nz)
    return math.atan2(sn, c), bx, by, bz, nx, ny, nz, c


@njit_inline
def derivatives(p, fl, seg_off, seg_n, seg_dt, prop_t, props, atm_t, cd_t, lift_t, brake_t,
                t, y, phase, seg, cfg, cda, dy, diag, prop, atm):
    """dy/dt of the state y in ``phase``; diagnostics into ``diag``. ``prop`` and ``atm`` are work arrays.

    The model's arrays come one by one, taken out of the KernelModel once per flight: reading them from
    the tuple inside the step loop costs a reference-count update per array and per call (~300 ns)."""
    segment_rows(seg_off, seg_n, seg_dt, prop_t, props, seg, t, prop)
    z = y[IZ]
    atmosphere_rows(atm_t, p[PR_H0], p[PR_DU], z, atm)
    rho = atm[A_RHO]
    mass = prop[P_MASS]
    vx, vy, vz = y[IVX], y[IVY], y[IVZ]
    # air-relative velocity, eq. 2.1
    ax_ = vx - atm[A_WE]
    ay_ = vy - atm[A_WN]
    az_ = vz
    vair = math.sqrt(ax_ * ax_ + ay_ * ay_ + az_ * az_)
    g = G0_MPS2
    if fl[FL_GRAVITY] != GRAV_CONSTANT:
        r = p[PR_R0] + z
        g = p[PR_MU] / (r * r)  # eq. 3.34
    # Earth rotation (eq. 3.29, 3.31)
    cx = cy = cz = 0.0
    if fl[FL_ROTATION] == 1:
        ox, oy, oz = p[PR_OMX], p[PR_OMY], p[PR_OMZ]
        # -2 Omega x v
        cx = -2.0 * (oy * vz - oz * vy)
        cy = -2.0 * (oz * vx - ox * vz)
        cz = -2.0 * (ox * vy - oy * vx)
        # -Omega x (Omega x r), r relative to the site
        rx, ry, rz = y[IX], y[IY], y[IZ]
        wr_x = oy * rz - oz * ry
        wr_y = oz * rx - ox * rz
        wr_z = ox * ry - oy * rx
        cx -= oy * wr_z - oz * wr_y
        cy -= oz * wr_x - ox * wr_z
        cz -= ox * wr_y - oy * wr_x
        cz -= p[PR_FRAME_Z]  # vertical part of -Omega x (Omega x R_o)
    sound = atm[A_SOUND]
    aref = prop[P_AREF]
    thrust_p = prop[P_THRUST]
    speed_for_cd = vair
    if phase == PH_RAIL:
        speed_for_cd = math.sqrt(vx * vx + vy * vy + vz * vz)
    mach = speed_for_cd / sound if sound > 0 else 0.0
    re_unit = rho * speed_for_cd / atm[A_MU] if atm[A_MU] > 0 else 0.0
    lift_rows(lift_t, p[PR_MACH0], p[PR_DMACH], cfg, mach, prop)  # CNa, CP and damping at this Mach number
    model = fl[FL_ATTITUDE] if phase == PH_FREE else ATT_NONE
    alpha, cos_a = 0.0, 1.0
    bx = by = bz = nx = ny = nz = 0.0
    if model == ATT_PITCH:
        alpha, bx, by, bz, nx, ny, nz, cos_a = axis_angle(y, ax_, ay_, az_, vair)
    elif model == ATT_THESIS:
        alpha = y[IA]
        cos_a = math.cos(alpha)
    cd = (with_brake(drag_table(cd_t, p[PR_MACH0], p[PR_DMACH], p[PR_RE0], p[PR_DRE], cfg, mach, re_unit, alpha,
                                fl[FL_CD_AOA]),
                     brake_t, p[PR_MACH0], p[PR_DMACH], y[IBRK], mach, p[PR_BRK_OVERRIDE])  # the air brake's
          + lift_t[cfg, 0, LF_KIND] * alpha * alpha)  # eq. 4.55 as k alpha^2
    q = 0.5 * rho * vair * vair
    dy[IX] = vx
    dy[IY] = vy
    dy[IZ] = vz
    for i in range(IA, IBRK + 1):
        dy[i] = 0.0
    thrust = 0.0
    drag = 0.0
    if phase == PH_RAIL:
        ex, ey, ez = p[PR_EL_X], p[PR_EL_Y], p[PR_EL_Z]
        s = vx * ex + vy * ey + vz * ez
        drag = 0.5 * rho * s * abs(s) * aref * cd  # eq. 3.35 uses the ground speed on the rail
        thrust = thrust_p
        along = (thrust - drag) / mass - g * ez + (cx * ex + cy * ey + cz * ez)  # eq. 3.35 projected on e_l
        if along < 0.0 and y[IX] * ex + y[IY] * ey + (y[IZ] - p[PR_Z0]) * ez <= 0.0:
            along = 0.0  # the pad holds the rocket until the thrust exceeds its weight along the rail
        dy[IVX] = along * ex
        dy[IVY] = along * ey
        dy[IVZ] = along * ez
        q = 0.5 * rho * s * s
    elif phase == PH_DESCENT:
        drag = 0.5 * rho * vair * cda  # recovery devices (section 4.5.3): D = 1/2 rho |vt| CdA vt
        dy[IVX] = -drag * ax_ / mass + cx
        dy[IVY] = -drag * ay_ / mass + cy
        dy[IVZ] = -drag * az_ / mass - g + cz
        drag = drag * vair
        cd = cda / aref
    else:
        # Free flight: drag along the air speed (3.33) and the thrust's part along it, T cos(alpha) (3.32).
        # With the pitch model the body axis b is state: it turns under the restoring moment of eq. 3.38 and
        # the damping of 3.40 and 3.43 - for a fixed air-speed direction this is eq. 3.47, I alpha'' +
        # (C_md + I') alpha' + C_ms alpha = 0, in vector form (torque C_ms sin(alpha) about b x u) - and the
        # thrust's other part T sin(alpha) and the tilted body's normal force q A CNa sin(alpha) (eq. 4.29 ff.)
        # act across the air speed, towards where the rocket points. With a fast rocket the axis settles on
        # the air speed within a few oscillations and this is the thesis's model; off a slow rail, where the
        # air-speed angle is large, the thrust keeps pushing where the rocket points. Once the axis has
        # followed the air speed (model 0), the whole thrust acts along it.
        inv = 1.0 / vair if vair > 1e-9 else 0.0
        thrust = thrust_p * cos_a  # eq. 3.32
        dfac = 0.5 * rho * vair * aref * cd  # eq. 3.33
        fn = thrust_p + q * aref * prop[P_CNA] if model == ATT_PITCH else 0.0  # on n, |n| = sin(alpha)
        tx = thrust * inv
        dy[IVX] = (tx - dfac) * ax_ / mass + fn * nx / mass + cx
        dy[IVY] = (tx - dfac) * ay_ / mass + fn * ny / mass + cy
        dy[IVZ] = (tx - dfac) * az_ / mass + fn * nz / mass - g + cz
        drag = dfac * vair
        if model != 0:
            inertia = prop[P_INERTIA]
            xcm = prop[P_CM]
            arm = prop[P_XNOZ] - xcm
            c_md = 0.5 * rho * vair * aref * prop[P_DAMP] + prop[P_MDOT] * arm * arm  # eq. 3.40, 3.43
            c_ms = 0.5 * rho * vair * vair * aref * prop[P_CNA] * (prop[P_CP] - xcm)  # eq. 3.38
            damp = c_md + prop[P_IDOT]
            if model == ATT_THESIS:
                dy[IA] = y[IAD]
                dy[IAD] = -(damp * y[IAD] + c_ms * alpha) / inertia  # eq. 3.47
            else:
                # torque axis b x u/|u| (|.| = sin alpha): rotating b about it turns b towards the air speed
                ux, uy, uz = ax_ * inv, ay_ * inv, az_ * inv
                tqx, tqy, tqz = by * uz - bz * uy, bz * ux - bx * uz, bx * uy - by * ux
                wx, wy, wz = y[IWX], y[IWY], y[IWZ]
                dy[IWX] = (c_ms * tqx - damp * wx) / inertia
                dy[IWY] = (c_ms * tqy - damp * wy) / inertia
                dy[IWZ] = (c_ms * tqz - damp * wz) / inertia
                # b' = w x b (on the unnormalised state: its length stays 1 to the integration error)
                dy[IBX] = wy * y[IBZ] - wz * y[IBY]
                dy[IBY] = wz * y[IBX] - wx * y[IBZ]
                dy[IBZ] = wx * y[IBY] - wy * y[IBX]
    write_common(diag, mach, q, cd, thrust, drag, rho, atm[A_WE], atm[A_WN], dy[IVX], dy[IVY], dy[IVZ],
                 (thrust - drag) / mass, mass, prop[P_CM], prop[P_CP], vair, g, re_unit, aref, prop[P_INERTIA], alpha)


@njit
def derivatives_once(p, fl, seg_off, seg_n, seg_dt, prop_t, props, atm_t, cd_t, lift_t, brake_t, t, y, phase, seg, cfg, cda, dy,
                     diag, prop, atm):
    """`derivatives` as a function of its own, for the call sites off the integrator's hot path (after an
    event, the descent's Rosenbrock step): numba inlines the right-hand side only where a call per stage or
    per output sample matters, so it compiles the body three times rather than at every call site (first
    compile 34 -> 18 s of CPU)."""
    derivatives(p, fl, seg_off, seg_n, seg_dt, prop_t, props, atm_t, cd_t, lift_t, brake_t, t, y, phase, seg, cfg, cda, dy, diag,
                prop, atm)
