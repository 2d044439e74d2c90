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

else:

    def kernel(function):
        return function
