"""The compile switch for the model kernels.

The physics is written once, as plain scalar Python that numba compiles. Setting the
environment variable ``FDC_DISABLE_JIT=1`` before fdc is imported runs exactly the same code
interpreted (pure Python and numpy), for debugging, stepping through and coverage.
"""

from __future__ import annotations

import hashlib
import os
import shutil
from pathlib import Path

JIT_ENABLED = os.environ.get("FDC_DISABLE_JIT", "0").lower() in ("", "0", "false", "no")
KEEP_CACHES = 3  # compiled-kernel caches of other source versions kept on disk


def source_digest() -> str:
    """A digest of the package's source files (path, size, modification time).

    numba invalidates a cached kernel only when its own file changes, not when a kernel it
    calls or a constant it reads in another module does; a stale kernel then runs silently
    (or crashes on a changed array layout). Keying the cache directory on all sources makes
    any edit of the package recompile everything once.
    """
    package = Path(__file__).resolve().parents[1]
    digest = hashlib.sha1()
    for path in sorted(package.rglob("*.py")):
        stat = path.stat()
        digest.update(f"{path.relative_to(package)}:{stat.st_size}:{stat.st_mtime_ns};".encode())
    return digest.hexdigest()[:16]


def cache_directory() -> Path:
    """Where the compiled kernels of this source version are cached.

    ``$FDC_CACHE_DIR`` (default ``$XDG_CACHE_HOME/fdc`` or ``~/.cache/fdc``) / numba / digest.
    """
    base = os.environ.get("FDC_CACHE_DIR") or Path(
        os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache", "fdc"
    )
    return Path(base, "numba", source_digest())


def _prepare_cache(directory: Path) -> None:
    """Create the cache directory; drop all but the newest KEEP_CACHES of the others."""
    if directory.is_dir():
        return
    try:
        directory.mkdir(parents=True, exist_ok=True)
        others = sorted(
            (d for d in directory.parent.iterdir() if d.is_dir() and d != directory),
            key=lambda d: d.stat().st_mtime,
        )
        for old in others[: max(0, len(others) - KEEP_CACHES)]:
            shutil.rmtree(old, ignore_errors=True)
    except OSError:  # an unwritable cache: numba compiles in memory and warns
        pass


if JIT_ENABLED:
    import numba

    _cache = cache_directory()
    _prepare_cache(_cache)
    numba.config.CACHE_DIR = str(_cache)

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
