"""The compile switch for the model kernels.

The physics is written once, as plain scalar Python that numba compiles. Setting the
environment variable ``FDC_DISABLE_JIT=1`` before fdc is imported runs exactly the same code
interpreted (pure Python and numpy), for debugging, stepping through and coverage.
"""

from __future__ import annotations

import os

JIT_ENABLED = os.environ.get("FDC_DISABLE_JIT", "0").lower() in ("", "0", "false", "no")

if JIT_ENABLED:
    import numba

    def kernel(function):
        """Compile a scalar physics function (cached on disk between processes)."""
        return numba.njit(cache=True, fastmath=False, error_model="numpy")(function)

    def parallel_kernel(function):
        """Compile a loop over ensemble members whose `prange` loop runs on all cores."""
        return numba.njit(cache=True, fastmath=False, error_model="numpy", parallel=True)(function)

    def inline_kernel(function):
        """Compile a small kernel that is inlined into its callers (no call overhead)."""
        return numba.njit(cache=True, fastmath=False, error_model="numpy", inline="always")(
            function
        )

    prange = numba.prange

else:

    def kernel(function):
        return function

    parallel_kernel = inline_kernel = kernel
    prange = range
