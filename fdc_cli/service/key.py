"""Where the warm server of this fdc listens: a socket whose name is a digest of everything
that makes a warm process differ from a fresh one. Standard library only (every command
computes it, in a few milliseconds)."""

from __future__ import annotations

import hashlib
import os
import stat
import sys

PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

#: environment variables the key holds: fdc's, numba's (read once, at import), Python's and
#: those of the BLAS and OpenMP libraries (read when numpy loads them); HOME and
#: XDG_CACHE_HOME place the kernel cache when FDC_CACHE_DIR is not set; TZ, as what was
#: imported may have read it (each fork re-reads it too: time.tzset)
KEYED_PREFIXES = ("FDC_", "NUMBA_", "PYTHON", "OMP_", "OPENBLAS_", "MKL_")
KEYED_NAMES = ("HOME", "XDG_CACHE_HOME", "TZ")
UNKEYED = ("FDC_SERVER",)  # whether to use a server changes nothing in it
MAX_SOCKET_PATH = 100  # bytes: a Unix socket path holds at most 107


def package_digest() -> str:
    """A digest of every file of the package (path, size, modification time): the kernel
    sources that model/_jit.source_digest covers and the rest (CLI, formats, bundled data)."""
    digest = hashlib.sha1()
    for root, folders, files in os.walk(PACKAGE):
        folders[:] = sorted(f for f in folders if f != "__pycache__")
        for name in sorted(f for f in files if not f.startswith(".")):
            path = os.path.join(root, name)
            try:
                info = os.stat(path)
            except OSError:  # vanished while being listed
                continue
            relative = os.path.relpath(path, PACKAGE)
            digest.update(f"{relative}:{info.st_size}:{info.st_mtime_ns};".encode())
    return digest.hexdigest()


def server_key(environ: dict[str, str] | None = None) -> str:
    """The key of a server that runs commands as this process would: the package's files and
    place, the interpreter, the user, the kernel cache directory and the keyed variables."""
    environ = dict(os.environ if environ is None else environ)
    if environ.get("FDC_CACHE_DIR"):  # relative: to the current folder, as _jit reads it
        environ["FDC_CACHE_DIR"] = os.path.abspath(environ["FDC_CACHE_DIR"])
    parts = [package_digest(), PACKAGE, sys.executable, str(os.getuid())]
    parts += sorted(
        f"{name}={value}"
        for name, value in environ.items()
        if (name.startswith(KEYED_PREFIXES) or name in KEYED_NAMES) and name not in UNKEYED
    )
    return hashlib.sha1("\0".join(parts).encode(errors="surrogateescape")).hexdigest()[:16]


def fallback_directory() -> str:
    """fdc-<uid> in $TMPDIR, else /tmp (tempfile would cost a command 5 ms to import)."""
    return os.path.join(os.environ.get("TMPDIR") or "/tmp", f"fdc-{os.getuid()}")


def server_directory() -> str:
    """The folder of the servers' sockets: $FDC_SERVER_DIR, else $XDG_RUNTIME_DIR/fdc, else
    fdc-<uid> in the temporary folder."""
    if os.environ.get("FDC_SERVER_DIR"):
        return os.path.abspath(os.environ["FDC_SERVER_DIR"])
    if os.environ.get("XDG_RUNTIME_DIR"):
        return os.path.join(os.environ["XDG_RUNTIME_DIR"], "fdc")
    return fallback_directory()


def any_socket() -> bool:
    """Whether some server may listen: a socket file in a folder servers use (a listing, far
    cheaper than the key, which a command without any server need not compute)."""
    for folder in (server_directory(), fallback_directory()):
        try:
            with os.scandir(folder) as entries:
                if any(entry.name.endswith(".sock") for entry in entries):
                    return True
        except OSError:  # no such folder
            continue
    return False


def private_directory(path: str, create: bool) -> bool:
    """Whether `path` is a real folder of this user's, closed to others (created, mode 0700,
    with `create`): only the user may talk to their server."""
    if create:
        try:
            os.makedirs(path, mode=0o700, exist_ok=True)
        except OSError:
            return False
    try:
        info = os.lstat(path)
    except OSError:
        return False
    mine = stat.S_ISDIR(info.st_mode) and info.st_uid == os.getuid()
    return mine and not info.st_mode & 0o077


def server_paths(key: str | None = None, create: bool = False) -> dict[str, str] | None:
    """The socket and log files of the server of `key` (default: this
    process's) in the first private folder (created with `create`); without `create` and
    without such a folder, those a server would have in the first folder still to be made.
    None: no folder can be used."""
    key = key or server_key()
    missing = None
    for folder in (server_directory(), fallback_directory()):
        if len(os.path.join(folder, key + ".sock").encode()) > MAX_SOCKET_PATH:
            continue
        if private_directory(folder, create):
            return _files(folder, key)
        if missing is None and not os.path.lexists(folder):
            missing = folder
    return None if create or missing is None else _files(missing, key)


def _files(folder: str, key: str) -> dict[str, str]:
    base = os.path.join(folder, key)
    return {"socket": base + ".sock", "log": base + ".log"}
