"""The short fuzz of the test suite: mutated scenarios, aircraft, campaign and trim files read
by fdc's validation commands, and the corpus's hand cases, end in a documented exit status
without a traceback, each in bounded time (issue 16). `make fuzz` runs the long one
(tests/fuzz/fuzz.py), which also mutates results files.
"""

from __future__ import annotations

import random
import signal
from contextlib import contextmanager

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from .cases import CORPUS, DOCUMENTED, Case, Workspace

#: seconds a case may take (most take a tenth of a second; CI machines are slow and shared)
CASE_SECONDS = 20.0
#: the file kinds of the short fuzz; damaged results files are the long fuzz's (HDF5 itself
#: can hang on some, which would stall the suite rather than fail it)
KINDS = ("scenario", "aircraft", "campaign", "trim")


@pytest.fixture(scope="module")
def workspace(tmp_path_factory) -> Workspace:
    return Workspace(tmp_path_factory.mktemp("fuzz"))


class Hang(Exception):
    pass


@contextmanager
def time_limit(seconds: float):
    """Fail a case that hangs instead of stalling the suite (SIGALRM, POSIX)."""

    def expire(signum, frame):
        raise Hang(f"no answer after {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def check(case: Case) -> None:
    with time_limit(3 * CASE_SECONDS):
        outcome = case.run()
    where = f"{case.kind} mutated from {case.seed.name}:\n{case.content!r:.2000}\n{outcome.err}"
    assert outcome.status in DOCUMENTED, where
    assert not outcome.traceback, where
    assert outcome.seconds < CASE_SECONDS, where


@settings(
    max_examples=300,
    deadline=None,
    derandomize=True,  # the same cases on every run: a failure in CI is reproducible
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(seed=st.integers(0, 2**64 - 1), kind=st.sampled_from(KINDS))
def test_mutated_input_files_end_in_a_documented_status(workspace, seed, kind):
    rng = random.Random(seed)
    case = workspace.case(rng, seed % 10**9, kinds=(kind,))
    check(case)


@pytest.mark.parametrize(
    "name", sorted(p.name for p in CORPUS.iterdir() if not p.name.startswith("results-"))
)
def test_the_hand_cases_end_in_a_documented_status(workspace, name):
    kind = name.split("-")[0]
    seed = workspace.folder / "scenarios" / "fuzz-corpus" / name
    case = Case(kind, seed, seed.read_text(encoding="utf-8"), 0)
    check(case)
