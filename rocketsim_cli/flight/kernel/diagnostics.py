"""The diagnostics both right-hand sides write next to the derivatives (forces.py for 3-DOF, rigid_body.py for
6-DOF): one layout, the first NDIAG slots with one meaning for every flight (flight/solve.py reads them), and the
6-DOF's own after them."""

from rocketsim_cli.flight.kernel.jit import njit_inline

(D_MACH, D_Q, D_CD, D_THRUST, D_DRAG, D_RHO, D_WE, D_WN, D_AX, D_AY, D_AZ, D_ALONG, D_MASS, D_CM, D_CP, D_VAIR,
 D_G, D_REUNIT, D_AREF, D_INERTIA, D_ALPHA) = range(21)
NDIAG = 21
# 6-DOF: aerodynamic forces and moments in body axes, alpha and beta, the geodetic height, the air's state and
# the air speed's components (the descent's Rosenbrock step linearises the drag in it)
(D_FX, D_FY, D_FZ, D_ML, D_MM, D_MN, D_AOA, D_BETA, D_H, D_TEMP, D_PRES, D_SOUND, D_UX, D_UY,
 D_UZ) = range(NDIAG, NDIAG + 15)
NDIAG6 = NDIAG + 15


@njit_inline
def write_common(diag, mach, q, cd, thrust, drag, rho, wind_e, wind_n, acc_e, acc_n, acc_up, along, mass, cm, cp,
                 vair, g, re_unit, aref, inertia, alpha):
    """The slots every flight has: Mach, dynamic pressure, CD, thrust, drag, air density, wind, the acceleration on
    east/north/up, the longitudinal one, mass, CM, CP (a body's moment reference), air speed, gravity, Reynolds
    number per metre, reference area, transverse inertia, angle of attack."""
    diag[D_MACH] = mach
    diag[D_Q] = q
    diag[D_CD] = cd
    diag[D_THRUST] = thrust
    diag[D_DRAG] = drag
    diag[D_RHO] = rho
    diag[D_WE] = wind_e
    diag[D_WN] = wind_n
    diag[D_AX] = acc_e
    diag[D_AY] = acc_n
    diag[D_AZ] = acc_up
    diag[D_ALONG] = along
    diag[D_MASS] = mass
    diag[D_CM] = cm
    diag[D_CP] = cp
    diag[D_VAIR] = vair
    diag[D_G] = g
    diag[D_REUNIT] = re_unit
    diag[D_AREF] = aref
    diag[D_INERTIA] = inertia
    diag[D_ALPHA] = alpha
