"""The compile switch for the model kernels.

The physics is written once, as plain scalar Python that numba compiles. Setting the
environment variable ``FDC_DISABLE_JIT=1`` before fdc is imported runs exactly the same code
interpreted (pure Python and numpy), for debugging, stepping through and coverage.

Reference counting. numba counts the references to every array it handles, with atomic
operations on the array's memory record. Where a function's control flow is not simple it
cannot drop the pairs it adds, and a named tuple of arrays (the loop's MemberArrays, Work,
ControlArrays, ...) handed to an inlined function costs a pair per array at every
evaluation of the derivative. So the kernels are compiled in two kinds:

- `kernel` (most of them): no reference counting at all (numba's ``_nrt=False``). Such a
  kernel reads and writes arrays it is given, makes views of them, and returns scalars; it
  cannot allocate an array, and must not return one (its caller would count a reference
  that was never taken).
- `managed_kernel`, `inline_kernel`, `parallel_kernel`: counted, as numba does by default.
  A kernel that allocates its scratch (the loop's `advance_member`, `signal_vector`, the
  functions called from Python that return arrays) is managed, and hands its arrays to
  the uncounted kernels that do the work. A kernel that returns a view of an array it was
  given is inlined, so that it takes its caller's kind.

numba passes an option it is not given from caller to callee, so each decorator states its
kind. Without the counting, a plain 600 s run integrates 1.4 times as fast, and the fixed cost
of a controller (its bus, references and block loop) fell from 0.8 to 0.2 of a plain run.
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

    _OPTIONS = {"cache": CACHE, "fastmath": False, "error_model": "numpy"}

    def kernel(function):
        """Compile a scalar physics function (cached on disk between processes), without
        reference counting: it allocates no array and returns none (module docstring)."""
        return numba.njit(**_OPTIONS, _nrt=False)(function)

    def managed_kernel(function):
        """Compile a kernel that allocates arrays or returns them (reference counted)."""
        return numba.njit(**_OPTIONS, _nrt=True)(function)

    def parallel_kernel(function):
        """Compile a loop over ensemble members whose `prange` loop runs on all cores."""
        return numba.njit(**_OPTIONS, parallel=True, _nrt=True)(function)

    def inline_kernel(function):
        """Compile a small kernel that is inlined into its callers (no call overhead; inlined,
        it is counted or not as its caller is)."""
        return numba.njit(**_OPTIONS, inline="always", _nrt=True)(function)

    prange = numba.prange

else:

    def kernel(function):
        return function

    parallel_kernel = inline_kernel = managed_kernel = kernel
    prange = range
