"""Local correction of an atmosphere model (thesis eq. 5.1).

T_c(z) = T_m(z) + (T_zl - T_m(z_l)) exp((z_l - z)/k) for z >= z_l, and the same for pressure with its own k.
Below the measurement altitude the offset is held constant.
"""

from __future__ import annotations

import numpy as np


def blend(values_model, z_m, z_local_m, value_local, value_model_at_local, k_m):
    """eq. 5.1 applied to one quantity."""
    z = np.asarray(z_m, float)
    decay = np.exp(np.minimum(z_local_m - z, 0.0) / k_m)  # eq. 5.1
    return np.asarray(values_model) + (value_local - value_model_at_local) * decay
