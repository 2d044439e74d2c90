"""Outputs are checked before a command starts (writable, not one of its inputs) and a write
that fails is one message with nothing left behind."""

from __future__ import annotations

import errno
import os
import pathlib
import shutil

import numpy as np
import pytest

from fdc_cli.errors import UsageError
from fdc_cli.formats import files
from fdc_cli.formats.files import OutputError, new_hdf5_file, write_text_atomic
from fdc_cli.formats.outputs import check_output_folder, check_outputs


def _left_over(folder: pathlib.Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def test_an_output_that_is_an_input_by_any_name_is_refused(tmp_path):
    source = tmp_path / "s.yaml"
    source.write_text("x: 1\n")
    (tmp_path / "hard.yaml").hardlink_to(source)
    (tmp_path / "soft.yaml").symlink_to(source)
    for name in ("s.yaml", "hard.yaml", "soft.yaml", "./sub/../s.yaml"):
        (tmp_path / "sub").mkdir(exist_ok=True)
        with pytest.raises(UsageError, match="would overwrite its own input"):
            check_outputs({"-o": tmp_path / name}, [source])
    check_outputs({"-o": tmp_path / "other.h5", "--junit": None}, [source, None])


def test_unwritable_outputs_are_refused_before_anything_runs(tmp_path, monkeypatch):
    (tmp_path / "a-file").write_text("")
    with pytest.raises(UsageError, match="a-file is not a folder"):
        check_outputs({"-o": tmp_path / "a-file" / "deeper" / "x.h5"}, [])
    with pytest.raises(UsageError, match="is a file, not a folder"):
        check_output_folder("-o", tmp_path / "a-file")
    with pytest.raises(UsageError, match="is a folder"):
        check_outputs({"-o": tmp_path}, [])
    os.mkfifo(tmp_path / "fifo")
    with pytest.raises(UsageError, match="not a regular file"):
        check_outputs({"-o": tmp_path / "fifo"}, [])

    def read_only(*args, **kwargs):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr("tempfile.mkstemp", read_only)
    with pytest.raises(UsageError, match=r"-o .*x\.h5: cannot be written in .*: Read-only file"):
        check_outputs({"-o": tmp_path / "new" / "x.h5"}, [])
    assert not (tmp_path / "new").exists()  # nothing created by the check


def test_a_full_disk_is_one_message_and_leaves_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "run.h5"
    target.write_bytes(b"the old results")

    def full(self, data):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(pathlib.Path, "write_bytes", full)
    message = r"run\.h5: cannot be written: No space left on device"
    with pytest.raises(OutputError, match=message), new_hdf5_file(target, 1000) as f:
        f.create_dataset("x", data=np.zeros(100))
    monkeypatch.undo()
    assert target.read_bytes() == b"the old results"
    assert _left_over(tmp_path) == ["run.h5"]


def test_a_large_file_needs_the_free_space_first(tmp_path, monkeypatch):
    monkeypatch.setattr(files, "IN_MEMORY_LIMIT", 10)
    usage = shutil.disk_usage(tmp_path)
    monkeypatch.setattr(shutil, "disk_usage", lambda path: usage._replace(free=2**20))
    big = new_hdf5_file(tmp_path / "big.h5", 10 * 2**20)
    with pytest.raises(OutputError, match="MiB needed, 1 MiB free"), big as f:
        f.create_dataset("x", data=np.zeros(10))
    assert _left_over(tmp_path) == []


def test_a_text_write_that_fails_leaves_no_temporary_file(tmp_path, monkeypatch):
    def failing(self, text, encoding=None):
        raise OSError(errno.EIO, os.strerror(errno.EIO))

    monkeypatch.setattr(pathlib.Path, "write_text", failing)
    with pytest.raises(OutputError, match=r"out\.csv: cannot be written: Input/output error"):
        write_text_atomic(tmp_path / "out.csv", "a,b\n")
    assert _left_over(tmp_path) == []


def test_commands_refuse_to_overwrite_their_input(fdc, tmp_path):
    scenario = tmp_path / "s.yaml"
    text = "initial: {state: {H: 1000}}\ntime: {duration: 0.1}\n"
    scenario.write_text(text)
    result = fdc("sim", scenario, "-o", scenario)
    assert result.code == 2 and "is the input file" in result.err
    assert scenario.read_text() == text
    assert fdc("sim", scenario, "-o", tmp_path / "r.h5", "-q").code == 0
    (tmp_path / "link.h5").hardlink_to(tmp_path / "r.h5")
    before = (tmp_path / "r.h5").read_bytes()
    for output in ("r.h5", "link.h5"):
        result = fdc("results", tmp_path / "r.h5", "--export", "json", "-o", tmp_path / output)
        assert result.code == 2 and "would overwrite its own input" in result.err
    assert (tmp_path / "r.h5").read_bytes() == before
    result = fdc("batch", scenario, "-o", tmp_path / "out", "--junit", scenario, "-q")
    assert result.code == 2 and "--junit" in result.err and "is the input file" in result.err
    assert scenario.read_text() == text
    (tmp_path / "a-file").write_text("")
    result = fdc("sim", scenario, "-o", tmp_path / "a-file" / "r.h5")
    assert result.code == 2 and "a-file is not a folder" in result.err
    assert result.err.count("\n") == 1  # one line, no traceback
