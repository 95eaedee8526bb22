"""The numerics kernel: numpy arrays and numbers only; numba-compiled, runnable with NUMBA_DISABLE_JIT=1."""
