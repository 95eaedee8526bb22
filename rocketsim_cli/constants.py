"""Physical constants in SI units, with their source."""

G0_MPS2 = 9.80665  # standard gravity (thesis eq. 4.3)
MU_EARTH_M3_S2 = 3.986004418e14  # Earth gravitational parameter (thesis eq. 3.34: 3.986e5 km^3/s^2)
OMEGA_EARTH_RAD_S = 7.2921e-5  # Earth rotation rate (thesis eq. 3.29)
R_AIR_J_KGK = 287.0  # specific gas constant of air (thesis eq. 3.3)
GAMMA_AIR = 1.4  # ratio of specific heats (thesis eq. 4.63)
R_UNIVERSAL_J_MOLK = 8.314462618  # universal gas constant
WGS84_A_M = 6378137.0  # WGS-84 semi-major axis
WGS84_F = 1.0 / 298.257223563  # WGS-84 flattening
SUTHERLAND_C1 = 1.458e-6  # kg/(m s K^0.5) (thesis eq. 4.60)
SUTHERLAND_S_K = 110.4  # K (thesis eq. 4.60)
KAPPA_VON_KARMAN = 0.4  # thesis section 3.1.1
BLACK_POWDER_DENSITY_KGM3 = 1750.0  # thesis section 4.2
OMEGA_WGS84_RAD_S = 7.292115e-5  # WGS-84 Earth rotation rate (NIMA TR8350.2), the 6-DOF Earth's
J2_EARTH = 1.08262982e-3  # second zonal harmonic (the value of NASA's NESC check-case set-up, TM-2015-218675)
R_AUTHALIC_M = 6371007.1809  # radius of the sphere with the WGS-84 ellipsoid's area (the NESC round Earth)
