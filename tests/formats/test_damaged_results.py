"""A damaged results file is one clear message naming the file and what is damaged (exit 2),
never a traceback: `fdc results` and `fdc plot` read it the same way."""

from __future__ import annotations

import h5py
import numpy as np
import pytest

from fdc_cli.errors import InputFileError
from fdc_cli.formats.hdf5_results import read_results, write_results

from .test_hdf5_results import make_results


@pytest.fixture
def results_file(tmp_path):
    path = tmp_path / "run.h5"
    write_results(make_results(), path)
    return path


def _list_as_json(path, key: str) -> None:
    with h5py.File(path, "a") as f:
        listed = [k.decode() if isinstance(k, bytes) else k for k in f.attrs["json_attributes"]]
        f.attrs["json_attributes"] = np.array([*listed, key], dtype=h5py.string_dtype())


def test_an_attribute_with_invalid_json(results_file):
    _list_as_json(results_file, "stop_reason")  # plain text, not JSON
    with pytest.raises(InputFileError, match="attribute 'stop_reason' is not valid JSON"):
        read_results(results_file)


def test_a_json_attribute_that_is_not_text(results_file):
    _list_as_json(results_file, "seed")  # an integer
    with pytest.raises(InputFileError, match="'seed' is listed in json_attributes but holds no"):
        read_results(results_file)


def test_a_corrupted_object_header(results_file):
    data = bytearray(results_file.read_bytes())
    headers = []
    at = data.find(b"OHDR")
    while at >= 0:
        headers.append(at)
        at = data.find(b"OHDR", at + 1)
    for at in headers[2:]:  # every signal's header (the root and the first groups stay)
        data[at + 6 : at + 30] = bytes(b ^ 0xFF for b in data[at + 6 : at + 30])
    results_file.write_bytes(bytes(data))
    with pytest.raises(InputFileError) as info:
        read_results(results_file)
    (problem,) = info.value.problems
    assert problem.file == str(results_file) and "damaged results file" in problem.message


@pytest.mark.parametrize("command", ["results", "plot"])
def test_the_commands_report_it_in_one_line(fdc, results_file, tmp_path, command):
    _list_as_json(results_file, "stop_reason")
    args = [command, results_file] + (["-o", tmp_path / "x.png"] if command == "plot" else [])
    result = fdc(*args)
    assert result.code == 2
    assert result.err.splitlines() == [
        f"fdc: error: {results_file}: damaged results file: attribute 'stop_reason' is not "
        "valid JSON (Expecting value: line 1 column 1 (char 0))"
    ]


def test_a_named_datatype_where_a_signal_should_be(results_file):
    with h5py.File(results_file, "a") as f:
        group = next(name for name in f if isinstance(f[name], h5py.Group) and name != "trim")
        signal = next(name for name in f[group] if name not in ("time", "member"))
        del f[group][signal]
        f[group][signal] = np.dtype("f8")  # a committed datatype, not a dataset
    with pytest.raises(InputFileError, match=f"/{group}/{signal} is not a signal dataset"):
        read_results(results_file)
