"""Checking a command's outputs before it starts: writable, and none of them is an input.

    check_outputs({"-o": out, "--junit": junit}, inputs=[scenario_file])   # UsageError
    check_output_folder("-o", outdir)

A run that would end in an unwritable output (a read-only file system, a parent that is a
file, a folder without write permission, a device) or would overwrite one of its own inputs
(the same file by any name: symbolic or hard links) is refused at once, with exit status 2,
not found only after the whole run.
"""

from __future__ import annotations

import os
import stat
import tempfile
from collections.abc import Iterable, Mapping
from pathlib import Path

from ..errors import UsageError

Where = str | os.PathLike


def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def _existing_ancestor(path: Path) -> Path:
    """The nearest of path's folders (path itself excluded) that exists, or what stands in
    its place (a file where a folder is needed)."""
    parent = path.absolute().parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    return parent


def _probe(option: str, folder: Path, path: Path) -> None:
    """UsageError unless a file can be created in `folder` (the way the output is written)."""
    if not folder.is_dir():
        raise UsageError(f"{option} {path}: cannot be written: {folder} is not a folder")
    try:
        fd, probe = tempfile.mkstemp(dir=folder, prefix=".fdc-write-test.", suffix=".tmp")
    except OSError as exc:
        reason = exc.strerror or str(exc)
        raise UsageError(f"{option} {path}: cannot be written in {folder}: {reason}") from None
    os.close(fd)
    os.unlink(probe)


def check_output_file(option: str, path: Where) -> None:
    """UsageError unless `path` can be written (created or replaced) as a regular file."""
    path = Path(path)
    if path.is_dir():
        raise UsageError(f"{option} {path}: is a folder; give a file name")
    if path.exists() and not stat.S_ISREG(path.stat().st_mode):
        raise UsageError(f"{option} {path}: exists and is not a regular file (a device?)")
    _probe(option, _existing_ancestor(path), path)


def check_output_folder(option: str, path: Where) -> None:
    """UsageError unless `path` is (or can become) a folder that files can be written in."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise UsageError(f"{option} {path}: is a file, not a folder")
    _probe(option, path if path.is_dir() else _existing_ancestor(path), path)


def check_outputs(
    outputs: Mapping[str, Where | None], inputs: Iterable[Where | None], writable: bool = True
) -> None:
    """UsageError when an output (option -> path; None: not given) is one of the inputs or
    (unless `writable` is False: checked already) cannot be written."""
    sources = [Path(p) for p in inputs if p]
    for option, output in outputs.items():
        if not output:
            continue
        output = Path(output)
        for source in sources:
            if _same_file(output, source) or output.absolute() == source.absolute():
                raise UsageError(
                    f"{option} {output}: is the input file {source}; the command would "
                    "overwrite its own input (choose another output name)"
                )
        if writable:
            check_output_file(option, output)
