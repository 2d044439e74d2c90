"""Writing output files safely: atomically, never half-written, one clear message on failure.

    with replaced_atomically("out.csv") as tmp:    # write tmp; renamed onto out.csv at the end
        tmp.write_text(...)
    with new_hdf5_file("run.h5", size) as f:        # an h5py.File, written out at the end

SIGINT and SIGTERM wait until the file is in place (formats/interrupts.py); a write that fails
(a full disk, a read-only file system, no permission) leaves no temporary file and raises
OutputError (exit status 2) naming the file and the reason.
"""

from __future__ import annotations

import io
import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from ..errors import UsageError
from .interrupts import deferred_signals

#: HDF5 files up to this size [bytes] are built in memory and written in one go (h5py, when
#: the disk fills up mid-file, floods stderr and may crash); larger ones are written directly
#: after a check of the free space
IN_MEMORY_LIMIT = 128 * 2**20


class OutputError(UsageError):
    """An output file could not be written (nothing was written)."""


def write_failure(path: Path, exc: OSError) -> OutputError:
    """The OutputError of a write of `path` that failed with `exc`."""
    reason = exc.strerror or str(exc)
    return OutputError(f"{path}: cannot be written: {reason} (nothing written)")


@contextmanager
def replaced_atomically(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path in the folder of `path` to write to. On success it gets the
    permissions of a new file (0666 less the umask) and is renamed onto `path`, so readers see
    the old file or the complete new one; on any error it is removed (an OSError becomes
    OutputError)."""
    path = Path(path)
    with deferred_signals():
        tmp = temporary_beside(path)
        try:
            yield tmp
        except OSError as exc:
            tmp.unlink(missing_ok=True)
            raise write_failure(path, exc) from None
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
        put_in_place(tmp, path)


def temporary_beside(path: Path) -> Path:
    """A new empty temporary file in the folder of `path` (created if need be), hidden
    (.NAME.XXXX.tmp); OutputError when it cannot be made."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as exc:
        raise write_failure(path, exc) from None
    os.close(fd)
    return Path(tmp)


def put_in_place(tmp: Path, path: Path) -> None:
    """Give the written temporary file `tmp` the permissions of a new file (0666 less the
    umask) and rename it onto `path` (same folder: atomic); on failure it is removed and
    OutputError raised."""
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise write_failure(path, exc) from None


def check_free_space(path: Path, size: int) -> None:
    """OutputError when the disk of `path` has not room for `size` bytes (and a margin)."""
    free = shutil.disk_usage(path.parent).free
    if free < size * 1.05 + 2**20:
        raise OutputError(
            f"{path}: cannot be written: about {size / 2**20:,.0f} MiB needed, "
            f"{free / 2**20:,.0f} MiB free on its disk (nothing written)"
        )


def write_text_atomic(path: str | Path, text: str) -> None:
    """Write text (UTF-8) through a temporary file renamed into place."""
    with replaced_atomically(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


@contextmanager
def new_hdf5_file(path: str | Path, size: int, **options) -> Iterator:
    """An h5py.File to fill, written atomically to `path` when the block ends. `size`: the
    bytes of data it will hold (to choose between memory and disk, and check free space)."""
    import h5py

    path = Path(path)
    with replaced_atomically(path) as tmp:
        if size <= IN_MEMORY_LIMIT:
            image = io.BytesIO()
            with h5py.File(image, "w", **options) as f:
                yield f
            tmp.write_bytes(image.getbuffer())
            return
        check_free_space(path, size)
        with h5py.File(tmp, "w", **options) as f:
            yield f
