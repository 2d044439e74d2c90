"""The compile switch for the model kernels.

The physics is written once, as plain scalar Python that numba compiles. Setting the
environment variable ``FDC_DISABLE_JIT=1`` before fdc is imported runs exactly the same code
interpreted (pure Python and numpy), for debugging, stepping through and coverage.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import stat
import tempfile
import time
from pathlib import Path

JIT_ENABLED = os.environ.get("FDC_DISABLE_JIT", "0").lower() in ("", "0", "false", "no")
KEEP_CACHES = 3  # compiled-kernel caches of other source versions kept on disk
USED = "last-used"  # stamp file touched whenever a cache directory is used


#: the subpackages whose modules are compiled or feed compiled code (constants, layouts);
#: with the package's top-level modules, the sources the kernel cache is keyed on. Editing
#: the file formats, the CLI or the batch tools recompiles nothing. A test checks that every
#: kernel module's imports stay inside (tests/model/test_kernel_cache.py).
KERNEL_PACKAGES = ("model", "autopilot", "control", "navigation", "simulation")


def kernel_sources() -> list[Path]:
    """The package's top-level modules and those of KERNEL_PACKAGES, sorted."""
    package = Path(__file__).resolve().parents[1]
    paths = list(package.glob("*.py"))
    for name in KERNEL_PACKAGES:
        paths.extend((package / name).rglob("*.py"))
    return sorted(p for p in paths if not p.name.startswith("."))  # no editor lock files


def source_digest() -> str:
    """A digest of the kernel sources (kernel_sources: path, size, modification time).

    numba invalidates a cached kernel only when its own file changes, not when a kernel it
    calls or a constant it reads in another module does; a stale kernel then runs silently
    (or crashes on a changed array layout). Keying the cache directory on all the sources
    compiled code can depend on makes any edit of them recompile everything once. Files that
    vanish while being listed are skipped.
    """
    package = Path(__file__).resolve().parents[1]
    digest = hashlib.sha1()
    for path in kernel_sources():
        try:
            stat = path.stat()
        except OSError:
            continue
        digest.update(f"{path.relative_to(package)}:{stat.st_size}:{stat.st_mtime_ns};".encode())
    return digest.hexdigest()[:16]


def cache_base() -> Path | None:
    """``$FDC_CACHE_DIR``, else ``$XDG_CACHE_HOME/fdc``, else ``~/.cache/fdc`` (absolute);
    without a home directory this user's private temporary folder, or None."""
    if os.environ.get("FDC_CACHE_DIR"):
        return Path(os.environ["FDC_CACHE_DIR"]).absolute()
    if os.environ.get("XDG_CACHE_HOME"):
        return Path(os.environ["XDG_CACHE_HOME"]).absolute() / "fdc"
    try:
        return Path.home() / ".cache" / "fdc"
    except RuntimeError:  # no home directory
        return private_temp_directory()  # None: no safe place


def private_temp_directory() -> Path | None:
    """A folder of this user's only under the system temporary directory, or None.

    numba reads its cache index with pickle: a folder another user could write to would let
    them run code in fdc. The folder is created with mode 0700; an existing one is used only
    when it is a real directory (not a link) owned by this user and closed to others.
    """
    if not hasattr(os, "getuid"):  # pragma: no cover - no POSIX ownership to check
        return None
    path = Path(tempfile.gettempdir()) / f"fdc-cache-{os.getuid()}"
    try:
        path.mkdir(mode=0o700)
    except FileExistsError:
        pass
    except OSError:
        return None
    try:
        info = path.lstat()
    except OSError:
        return None
    private = stat.S_ISDIR(info.st_mode) and info.st_uid == os.getuid()
    return path if private and not info.st_mode & 0o077 else None


def _writable_directory(directory: Path) -> bool:
    try:
        directory.mkdir(parents=True, exist_ok=True)
        (directory / USED).touch()  # also marks the directory as recently used
        return True
    except OSError:
        return False


def _prune(numba_dir: Path, current: Path) -> None:
    """Drop all but the KEEP_CACHES most recently used other caches (never `current`)."""

    def last_used(d: Path) -> float:
        try:
            return (d / USED).stat().st_mtime
        except OSError:
            return d.stat().st_mtime

    try:
        others = sorted(
            (d for d in numba_dir.iterdir() if d.is_dir() and d != current), key=last_used
        )
        week = 7 * 86400.0
        for old in others[: max(0, len(others) - KEEP_CACHES)]:
            if time.time() - last_used(old) > week:  # not in use by another checkout
                shutil.rmtree(old, ignore_errors=True)
    except OSError:
        pass


def cache_directory() -> Path | None:
    """The directory of the compiled kernels of this source version, created and writable:
    cache_base()/numba/digest, else the same in this user's private temporary folder
    (private_temp_directory), else None: no disk cache (numba would otherwise fall back to
    the package's __pycache__, which is not keyed on the sources)."""
    digest = source_digest()
    base = cache_base()
    if base is not None:
        directory = base / "numba" / digest
        new = not directory.is_dir()
        if _writable_directory(directory):
            if new:  # a new source version: the time to drop old ones
                _prune(directory.parent, directory)
            return directory
    private = private_temp_directory()
    if private is None:
        return None
    fallback = private / "numba" / digest
    return fallback if _writable_directory(fallback) else None


if JIT_ENABLED:
    import numba

    _cache = cache_directory()
    CACHE = _cache is not None  # False: compile in every process (no safe place to cache)
    if CACHE:
        numba.config.CACHE_DIR = str(_cache)

    def kernel(function):
        """Compile a scalar physics function (cached on disk between processes)."""
        return numba.njit(cache=CACHE, fastmath=False, error_model="numpy")(function)

    def parallel_kernel(function):
        """Compile a loop over ensemble members whose `prange` loop runs on all cores."""
        return numba.njit(cache=CACHE, fastmath=False, error_model="numpy", parallel=True)(function)

    def inline_kernel(function):
        """Compile a small kernel that is inlined into its callers (no call overhead)."""
        return numba.njit(cache=CACHE, fastmath=False, error_model="numpy", inline="always")(
            function
        )

    prange = numba.prange

else:

    def kernel(function):
        return function

    parallel_kernel = inline_kernel = kernel
    prange = range
