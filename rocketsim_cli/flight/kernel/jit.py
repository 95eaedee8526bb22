"""The one numba decorator: cache=True, no fastmath. NUMBA_DISABLE_JIT=1 runs the kernel as plain Python."""

import numba

njit = numba.njit(cache=True, nogil=True)
