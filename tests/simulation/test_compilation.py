"""Compiling a run's kernels is announced when it takes long, timed apart from the
integration, and its time remembered as the next estimate (simulation/compilation.py)."""

from __future__ import annotations

import json
import time
from collections import Counter
from types import SimpleNamespace

import numpy as np
import pytest

from fdc_cli.simulation import compilation


class SlowDispatcher:
    """Stands for a numba dispatcher whose compile takes `seconds`."""

    def __init__(self, seconds: float):
        self.seconds, self.signatures = seconds, []

    def compile(self, signature):
        time.sleep(self.seconds)
        self.signatures.append(signature)


@pytest.fixture
def notes(monkeypatch, tmp_path):
    monkeypatch.setenv("FDC_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(compilation, "NOTICE_AFTER", 0.05)
    said: list[str] = []
    monkeypatch.setattr(compilation, "notify", said.append)
    return said


def test_a_long_compile_is_announced_once_and_remembered(notes, tmp_path):
    slow = SlowDispatcher(0.3)
    seconds = compilation.compile_calls([(slow, (1.0, np.zeros(3)))], "autopilot")
    assert seconds >= 0.3
    assert len(notes) == 1
    assert "compiling the simulation kernels for this kind of run (autopilot)" in notes[0]
    never = compilation._duration(compilation.FIRST_ESTIMATES["autopilot"])  # never compiled here
    assert f"about {never}; cached in {tmp_path}" in notes[0]
    assert [str(t) for t in slow.signatures[0]] == ["float64", "array(float64, 1d, C)"]
    remembered = json.loads((tmp_path / compilation.TIMES_FILE).read_text())
    assert remembered["autopilot"] == pytest.approx(seconds, abs=0.1)
    compilation.compile_calls([(SlowDispatcher(0.3), (1.0,))], "autopilot")
    assert "about 0 s" in notes[1]  # the next estimate is the last time measured


def test_a_cached_kernel_loads_silently(notes, tmp_path):
    compilation.compile_calls([(SlowDispatcher(0.0), (1.0,))], "plain")
    time.sleep(0.1)  # the announcement would have come by now
    assert notes == []
    assert not (tmp_path / compilation.TIMES_FILE).exists()


def test_a_damaged_times_file_gives_the_default_estimate(notes, tmp_path):
    (tmp_path / compilation.TIMES_FILE).write_text("{not json")
    compilation.compile_calls([(SlowDispatcher(0.2), (1.0,))], "plain")
    plain = compilation._duration(compilation.FIRST_ESTIMATES["plain"])
    assert f"about {plain};" in notes[0]  # plain's default


class SlowLoad(SlowDispatcher):
    """A dispatcher whose kernel takes `seconds` to load from numba's cache (a hit), or,
    with `missed`, to compile (a miss), as numba's dispatcher stats count them."""

    def __init__(self, seconds: float, missed: bool):
        super().__init__(seconds)
        self.missed = missed
        self.stats = SimpleNamespace(cache_misses=Counter())

    def compile(self, signature):
        super().compile(signature)
        if self.missed:
            self.stats.cache_misses[signature] += 1


def test_a_load_that_only_took_long_leaves_the_estimate(notes, tmp_path):
    compilation._remember("control laws", 200.0)
    compilation.compile_calls([(SlowLoad(0.1, missed=False), (1.0,))], "control laws")
    assert compilation.compile_times()["control laws"] == 200.0  # a cache hit
    seconds = compilation.compile_calls([(SlowLoad(0.1, missed=True), (1.0,))], "control laws")
    assert compilation.compile_times()["control laws"] == pytest.approx(seconds, abs=0.05)


def test_a_kind_never_compiled_is_estimated_by_its_longest_part():
    estimates = compilation.FIRST_ESTIMATES
    assert compilation.first_estimate("plain") == estimates["plain"]
    both = max(estimates["autopilot"], estimates["turbulence"])
    assert compilation.first_estimate("autopilot, turbulence") == both
    assert compilation.first_estimate("control laws, stepped") == estimates["control laws"]
    assert compilation.first_estimate("a part not listed") == estimates["plain"]
