"""The numba decorators: cache=True, no fastmath. NUMBA_DISABLE_JIT=1 runs the kernel as plain Python.

`njit_inline` is for the functions that take the whole KernelModel tuple in the hot path: a call that is
not inlined passes the tuple by value and increments and decrements the reference count of each of its
arrays, which cost 270 ns per call against ~60 ns for the arithmetic (benchmarks/RESULTS.md).
"""

import numba

njit = numba.njit(cache=True, nogil=True)
njit_inline = numba.njit(cache=True, nogil=True, inline="always")
