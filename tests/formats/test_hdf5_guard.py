"""Files on which the HDF5 library loops forever are reported as damaged within a time limit,
never a hang: the read runs first in a forked child (formats/hdf5_guard.py)."""

from __future__ import annotations

import os
import signal
import time

import pytest

from fdc_cli.errors import InputFileError
from fdc_cli.formats import hdf5_guard
from fdc_cli.formats.hdf5_results import read_results

from ..conftest import ROOT

#: a results file with 1780 bytes zeroed by the fuzzer: h5py's attrs.get never returns on it
LOOPING = ROOT / "tests" / "data" / "damaged" / "results-attribute-loop.h5"

pytestmark = pytest.mark.skipif(not hasattr(os, "fork"), reason="POSIX fork")


def test_a_read_that_returns_or_raises_passes():
    assert hdf5_guard.probe(lambda: 42) is None
    assert hdf5_guard.probe(lambda: 1 / 0) is None  # the caller's own read reports errors


def test_a_read_that_never_finishes_is_stopped_at_the_limit():
    started = time.perf_counter()
    why = hdf5_guard.probe(lambda: time.sleep(60), seconds=0.3)
    assert why is not None and "did not finish within 0.3 s" in why
    assert time.perf_counter() - started < 30  # the child was killed, not waited for


def test_a_read_that_crashes_the_library_is_reported():
    why = hdf5_guard.probe(lambda: os.kill(os.getpid(), signal.SIGSEGV))
    assert why == "the HDF5 library crashed reading it (SIGSEGV)"


def test_the_time_limit_grows_with_the_file_size():
    assert hdf5_guard.probe_seconds(0) == hdf5_guard.PROBE_SECONDS
    assert hdf5_guard.probe_seconds(2**30) > 40  # a GB file on a slow disk is not "damaged"


@pytest.fixture
def short_limit(monkeypatch):
    monkeypatch.setattr(hdf5_guard, "PROBE_SECONDS", 1.0)


def test_the_looping_file_is_a_damaged_results_file(short_limit):
    with pytest.raises(InputFileError, match="damaged results file: reading it did not finish"):
        read_results(LOOPING, guard=True)


@pytest.mark.parametrize("command", [["results"], ["results", "--json"], ["plot"]])
def test_fdc_results_and_plot_refuse_the_looping_file(fdc, tmp_path, short_limit, command):
    args = [*command, LOOPING]
    if command == ["plot"]:
        args += ["-o", tmp_path / "f.png"]
    result = fdc(*args)
    assert result.code == 2, result.err
    assert f"{LOOPING}: damaged results file: reading it did not finish" in result.err
    assert "Traceback" not in result.err
    if "--json" in command:
        assert '"exit_status": 2' in result.out


def test_a_good_file_reads_the_same_guarded(tmp_path):
    from fdc_cli.formats.hdf5_results import write_results

    from .test_hdf5_results import make_results

    path = tmp_path / "run.h5"
    write_results(make_results(), path)
    plain, guarded = read_results(path), read_results(path, guard=True)
    assert plain.signal_names() == guarded.signal_names()
    assert all((plain[n] == guarded[n]).all() for n in plain.signal_names())
