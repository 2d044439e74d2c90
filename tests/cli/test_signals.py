"""Ctrl-C and SIGTERM of `fdc sim` and `fdc batch`, black box: exit status, the files left
behind, the worker processes."""

from __future__ import annotations

import os
import pty
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

from ..conftest import ROOT

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="POSIX signals")

LONG = """\
initial: {trim: {speed: 45, altitude: 1000}}
time: {duration: 100000, step: 0.01, output_interval: 10}
"""
ENV = {**os.environ, "PYTHONPATH": str(ROOT)}  # this checkout's fdc in the subprocesses
SHORT = "initial: {trim: {speed: 45, altitude: 1000}}\ntime: {duration: 1, step: 0.01}\n"


@pytest.fixture
def python_sigint():
    """SIGINT raising KeyboardInterrupt in this process, as in an interactive Python, even
    when the tests run where SIGINT is ignored (a shell's background job)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


class Fdc:
    """`python -m fdc_cli ...` with stderr on a terminal (so that progress is shown)."""

    def __init__(self, *args, cwd: Path, env: dict | None = None):
        try:
            master, slave = pty.openpty()
        except OSError as exc:  # pragma: no cover - a machine without pseudo-terminals
            pytest.skip(f"no pseudo-terminal: {exc}")
        self.process = subprocess.Popen(
            [sys.executable, "-m", "fdc_cli", *map(str, args)],
            cwd=cwd, env=env or ENV, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=slave,
            restore_signals=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
        )  # fmt: skip
        os.close(slave)
        self.master, self.err = master, ""

    def _read(self, timeout: float) -> None:
        ready, _, _ = select.select([self.master], [], [], timeout)
        if ready:
            try:
                self.err += os.read(self.master, 65536).decode(errors="replace")
            except OSError:  # the process ended: the terminal is closed
                time.sleep(timeout)

    def wait_for(self, text: str, timeout: float = 900.0) -> None:
        """Until `text` is on stderr (the first run may compile the kernels: minutes)."""
        deadline = time.monotonic() + timeout
        while text not in self.err:
            assert self.process.poll() is None, f"ended early: {self.err}"
            assert time.monotonic() < deadline, f"no {text!r} on stderr: {self.err}"
            self._read(0.1)

    def stop(self, signum: int, timeout: float = 60.0) -> int:
        self.process.send_signal(signum)
        code = self.process.wait(timeout)
        for _ in range(5):
            self._read(0.05)
        os.close(self.master)
        return code

    def children(self) -> list[int]:
        pid = self.process.pid
        text = Path(f"/proc/{pid}/task/{pid}/children").read_text()
        return [int(p) for p in text.split()]


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0]
    except FileNotFoundError:
        return False
    return state != "Z"  # a zombie has ended


def _wait_gone(pids: list[int], seconds: float = 10.0) -> list[int]:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline and any(_alive(p) for p in pids):
        time.sleep(0.1)
    return [p for p in pids if _alive(p)]


def _temporary_files(folder: Path) -> list[str]:
    return [p.name for p in folder.rglob(".*.tmp")]


def test_sigterm_writes_partial_results_marked_incomplete_and_exits_143(tmp_path):
    """The file of an interrupted ensemble holds the samples computed, to the time reached."""
    (tmp_path / "long.yaml").write_text(LONG + "ensemble: {members: 2}\n")
    fdc = Fdc("sim", "long.yaml", "-o", "long.h5", cwd=tmp_path)
    fdc.wait_for("%")  # the progress bar: integrating
    assert fdc.stop(signal.SIGTERM) == 143
    assert "terminated (SIGTERM); partial results written to long.h5 (marked incomplete)" in fdc.err
    with h5py.File(tmp_path / "long.h5") as f:
        assert not f.attrs["complete"] and f.attrs["stop_reason"] == "interrupted"
        assert 0 < f["time"][-1] < 100000
        assert f["states/time"][-1] == f["time"][-1] == f.attrs["simulated_time"]
        assert f["states/V"].shape == (2, len(f["time"]))
        assert np.isfinite(f["states/V"][()]).all()  # no room kept for samples never computed
    assert _temporary_files(tmp_path) == []


def test_ctrl_c_keeps_a_complete_file_and_writes_the_partial_one_beside_it(tmp_path):
    (tmp_path / "long.yaml").write_text(LONG)
    (tmp_path / "short.yaml").write_text(SHORT)
    done = subprocess.run(
        [sys.executable, "-m", "fdc_cli", "sim", "short.yaml", "-o", "run.h5", "-q"],
        cwd=tmp_path, env=ENV, capture_output=True,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    fdc = Fdc("sim", "long.yaml", "-o", "run.h5", cwd=tmp_path)
    fdc.wait_for("%")
    assert fdc.stop(signal.SIGINT) == 130
    assert "partial results written to run.partial.h5" in fdc.err
    assert "the complete results in run.h5 are kept" in fdc.err
    with h5py.File(tmp_path / "run.h5") as f:
        assert f.attrs["complete"] and f["time"][-1] == pytest.approx(1.0)
    with h5py.File(tmp_path / "run.partial.h5") as f:
        assert not f.attrs["complete"]


def test_a_signal_during_the_final_write_is_not_lost(fdc, tmp_path, monkeypatch, python_sigint):
    from fdc_cli.formats.results_file import ResultsFile

    complete = ResultsFile._complete

    def interrupted_write(self, results):
        os.kill(os.getpid(), signal.SIGINT)  # Ctrl-C in the middle of the write
        complete(self, results)

    monkeypatch.setattr(ResultsFile, "_complete", interrupted_write)
    (tmp_path / "short.yaml").write_text(SHORT)
    result = fdc("sim", tmp_path / "short.yaml", "-o", tmp_path / "short.h5", "-q")
    assert result.code == 130
    assert "interrupted while writing the results; they were written, complete" in result.err
    with h5py.File(tmp_path / "short.h5") as f:
        assert f.attrs["complete"]
    assert _temporary_files(tmp_path) == []


def _batch(tmp_path: Path) -> Fdc:
    (tmp_path / "a-short.yaml").write_text(SHORT)
    (tmp_path / "b-long.yaml").write_text(LONG)
    (tmp_path / "c-long.yaml").write_text(LONG)
    files = ("a-short.yaml", "b-long.yaml", "c-long.yaml")
    fdc = Fdc("batch", *files, "-j", "2", "-o", "out", "--junit", "out/junit.xml", cwd=tmp_path)
    fdc.wait_for("1/3 runs")  # the short run has finished, the long one is running
    return fdc


def test_sigterm_of_a_batch_stops_its_workers_and_writes_the_summary(tmp_path):
    fdc = _batch(tmp_path)
    workers = fdc.children()
    assert workers
    assert fdc.stop(signal.SIGTERM) == 143
    assert _wait_gone(workers) == []
    assert "terminated (SIGTERM); 1 of 3 runs finished" in fdc.err
    summary = (tmp_path / "out" / "summary.csv").read_text().splitlines()
    statuses = [line.split(",")[4] for line in summary[1:]]
    assert statuses == ["passed", "interrupted", "interrupted"]
    junit = (tmp_path / "out" / "junit.xml").read_text()
    assert junit.count('type="interrupted"') == 2
    assert sorted(p.name for p in (tmp_path / "out").glob("*.h5")) == ["a-short.h5"]
    assert _temporary_files(tmp_path) == []


def test_the_workers_of_a_killed_batch_end_with_it(tmp_path):
    fdc = _batch(tmp_path)
    workers = fdc.children()
    assert fdc.stop(signal.SIGKILL) == -signal.SIGKILL
    assert _wait_gone(workers) == []


def test_the_watchdog_ends_a_process_whose_parent_is_gone():
    """The portable fallback of the parent-death signal: the parent is not the one expected."""
    code = "from fdc_cli.batch.lifetime import watch_parent; import time\n"
    code += "watch_parent(-1, 0.05); time.sleep(30)"
    started = time.monotonic()
    done = subprocess.run([sys.executable, "-c", code], env=ENV, timeout=30)
    assert done.returncode == -signal.SIGTERM and time.monotonic() - started < 20


def test_deferred_signals_act_after_the_block(python_sigint):
    from fdc_cli.formats.interrupts import deferred_signals

    steps = []
    with pytest.raises(KeyboardInterrupt), deferred_signals():
        os.kill(os.getpid(), signal.SIGINT)
        steps.append("after the signal")
    assert steps == ["after the signal"]  # the block ran to its end first


def test_sigterm_of_a_campaign_writes_its_summaries_marked_incomplete(tmp_path):
    (tmp_path / "base.yaml").write_text(LONG)
    (tmp_path / "c.yaml").write_text(
        "scenario: base.yaml\ngrid:\n  - {path: time.duration, values: [10, 100000]}\n"
    )
    fdc = Fdc("campaign", "run", "c.yaml", "-j", "2", "-o", "out", "--junit", "j.xml", cwd=tmp_path)
    fdc.wait_for("1/2 runs")
    workers = fdc.children()
    assert fdc.stop(signal.SIGTERM) == 143
    assert _wait_gone(workers) == []
    assert "terminated (SIGTERM); 1 of 2 runs finished" in fdc.err
    with h5py.File(tmp_path / "out" / "summary.h5") as f:
        assert not f.attrs["complete"]
        assert list(f["runs/status"].asstr()[:]) == ["passed", "interrupted"]
    assert (tmp_path / "j.xml").read_text().count('type="interrupted"') == 1
    assert _temporary_files(tmp_path) == []
