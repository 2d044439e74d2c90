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

Constant arguments. numba types a constant handed from one kernel to another (0, True, a
layout index such as R_H) as its literal value, and compiles the callee once for every value
it is given: `block_outputs` was compiled four times, seconds each. Such calls hand
`np.int64(...)` or `np.bool_(...)` instead, a typed value, and the callee compiles once.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import shutil
import stat
import sys
import tempfile
import time
from functools import cache
from pathlib import Path

import numpy as np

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

    CACHE_DIRECTORY = cache_directory()
    CACHE = CACHE_DIRECTORY is not None  # False: compile in every process (no safe place)
    if CACHE:
        numba.config.CACHE_DIR = str(CACHE_DIRECTORY)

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
    carray = numba.carray  # an array view of a pointer, in compiled code

    from numba.core import types as _types
    from numba.core.errors import TypingError as _TypingError
    from numba.extending import intrinsic as _intrinsic

    def _pointer_type(array):
        if not isinstance(array, _types.Array) or array.layout != "C":
            raise _TypingError(f"address: a C-contiguous array only, not {array}")
        return _types.CPointer(array.dtype)

    @_intrinsic
    def address(typingctx, array):
        """The address of a C-contiguous array's first element, as a typed pointer (for the
        compiled functions the loop calls through a pointer: compiled_function)."""

        def codegen(context, builder, signature, args):
            return context.make_array(signature.args[0])(context, builder, args[0]).data

        return _pointer_type(array)(array), codegen

    @_intrinsic
    def address_at(typingctx, array, index):
        """The address of element `index` of a C-contiguous one-dimensional array."""

        def codegen(context, builder, signature, args):
            data = context.make_array(signature.args[0])(context, builder, args[0]).data
            return builder.gep(data, [args[1]])

        return _pointer_type(array)(array, _types.intp), codegen

    def _call_address(context, builder, signature, args):
        """Call the C function at the address args[0] with args[1:] (signature's types)."""
        from llvmlite import ir

        returns = signature.return_type
        result = ir.VoidType() if returns == _types.void else context.get_value_type(returns)
        arguments = [context.get_value_type(a) for a in signature.args[1:]]
        function = builder.inttoptr(args[0], ir.FunctionType(result, arguments).as_pointer())
        value = builder.call(function, args[1:])
        return context.get_dummy_value() if returns == _types.void else value

    @_intrinsic
    def call_term_code(typingctx, function, variables, parameters, C):
        """CY_betadot from the term code at address `function` (model/term_code.py: a
        compiled_function's `.address`, an integer)."""
        return _types.float64(_types.intp, variables, parameters, C), _call_address

    @_intrinsic
    def address_number(typingctx, array):
        """The address of a C-contiguous array's first element, as an integer (an entry of
        a call frame: frame_pointer reads it back)."""

        def codegen(context, builder, signature, args):
            data = context.make_array(signature.args[0])(context, builder, args[0]).data
            return builder.ptrtoint(data, context.get_value_type(_types.intp))

        _pointer_type(array)  # (refuses other arrays)
        return _types.intp(array), codegen

    @_intrinsic
    def frame_pointer(typingctx, frame, k):
        """Entry k of a call frame (an int64 pointer: addresses from address_number) as a
        float64 pointer."""

        def codegen(context, builder, signature, args):
            number = builder.load(builder.gep(args[0], [args[1]]))
            return builder.inttoptr(number, context.get_value_type(signature.return_type))

        return _types.CPointer(_types.float64)(frame, _types.intp), codegen

    @_intrinsic
    def call_block_code(typingctx, function, frame, y, ydot, u, t):
        """Call the block code at address `function` (control/generated.py: a
        compiled_function's `.address`, an integer) with its call frame and vectors."""
        return _types.void(_types.intp, frame, y, ydot, u, t), _call_address

    @_intrinsic
    def call_equations_code(typingctx, function, x, n_x, u, n_u, w, prm, n_prm, terms, n_terms,
                            columns, code, xdot, engine_at, out, n_out, work, n_work):  # fmt: skip
        """Call the state equations at address `function` (thrust_equations.compiled_equations:
        a compiled_function's `.address`, an integer) with pointers and sizes."""
        arguments = (x, n_x, u, n_u, w, prm, n_prm, terms, n_terms, columns, code, xdot,
                     engine_at, out, n_out, work, n_work)  # fmt: skip
        return _types.void(_types.intp, *arguments), _call_address

    def compiled_function(signature):
        """Compile a function to a C-callable one of `signature` (numba's cfunc, cached on
        disk as the kernels are), which compiled code calls through a pointer without being
        compiled again for each such function. Counted, for numba's `carray` views of the
        pointers it is given (they own no memory: nothing to count)."""
        return numba.cfunc(signature, **_OPTIONS, nopython=True, _nrt=True)

else:

    def kernel(function):
        return function

    parallel_kernel = inline_kernel = managed_kernel = kernel
    prange = range

    def address(array, index=0):  # pragma: no cover - only compiled code takes addresses
        raise RuntimeError("address() is for compiled code only")

    address_at = address_number = frame_pointer = address
    call_term_code = call_block_code = call_equations_code = address

    compiled_function = None
    CACHE_DIRECTORY = None


def kernel_array(a) -> np.ndarray:
    """`a` as the kernels take an array from Python: writable, C-contiguous float64, copied
    only when it is not one. numba compiles a kernel once more for any other array type
    (read-only, as np.broadcast_to makes; strided, as a column of scipy's solution), and the
    functions called at an address take C-contiguous arrays only."""
    a = np.asarray(a, dtype=np.float64)
    return a if a.flags.writeable and a.flags.c_contiguous else np.array(a, order="C")


# --- generated code (control/generated.py, model/term_code.py) ------------------------------


def generated_module(source: str):
    """The module of generated `source` (which compiles its functions when it is imported):
    imported once per process, its file written once, named by the digest of the source, in
    the kernel cache's folder `generated` (numba keeps its compiled code beside it)."""
    return _generated(_digest(source), source)


def generated_before(source: str) -> bool:
    """Whether the module of `source` was compiled before (loaded here, or its file written:
    its compiled code is then in numba's cache)."""
    name = _module_name(_digest(source))
    return name in sys.modules or (_generated_directory() / f"{name}.py").exists()


def _digest(source: str) -> str:
    return hashlib.sha1(source.encode()).hexdigest()[:20]


def _module_name(digest: str) -> str:
    return f"fdc_generated_{digest}"


@cache
def _generated(digest: str, source: str):
    name = _module_name(digest)
    path = _generated_directory() / f"{name}.py"
    if not path.exists():
        temporary = path.with_suffix(f".{os.getpid()}.tmp")
        temporary.write_text(source)
        os.replace(temporary, path)  # whole, for a process that reads it at the same time
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


@cache
def _generated_directory() -> Path:
    """The kernel cache's folder `generated`, else a temporary folder of this process (no
    cache: compiled in every process)."""
    if CACHE_DIRECTORY is not None:
        directory = CACHE_DIRECTORY / "generated"
        try:
            directory.mkdir(exist_ok=True)
            return directory
        except OSError:
            pass
    return Path(tempfile.mkdtemp(prefix="fdc-generated-"))
