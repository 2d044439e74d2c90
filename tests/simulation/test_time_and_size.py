"""The time section's limits, the recording interval, and the size of a run estimated before
anything is allocated (issue 16, items 2 and 3)."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from fdc_cli.simulation.budget import (
    PER_MEMBER,
    RunTooLarge,
    check_size,
    estimate,
    memory_limit,
)
from fdc_cli.simulation.scenario import MIN_STEP, Scenario, TimeSection

ROOT = Path(__file__).resolve().parents[2]


def largest_divisor_up_to(steps: int, every: int) -> int:
    """The reference: the largest divisor of `steps` not above `every`, by trial."""
    return max(d for d in range(1, every + 1) if steps % d == 0)


@pytest.mark.parametrize(
    ("time", "field", "words"),
    [
        ({"duration": 10, "step": 1e-300}, "step", "too small (allowed: 1e-06 s"),
        ({"duration": 1e9}, "duration", "too long (allowed: up to 3.1536e+07 s"),
        ({"duration": 1, "step": 2}, "step", "must not exceed the duration"),
        ({"duration": 1, "step": 0.3}, "duration", "not a whole number of steps"),
        ({"duration": 1, "output_interval": 0.015}, "output_interval", "whole multiple"),
    ],
)
def test_time_values_outside_the_allowed_ranges_name_their_field(time, field, words):
    with pytest.raises(ValidationError) as info:
        TimeSection.model_validate(time)
    text = str(info.value)
    assert field in text and words in text


def test_the_smallest_step_is_accepted_and_its_record_interval_is_immediate():
    t = TimeSection(duration=1.0, step=MIN_STEP)
    assert t.steps == 1_000_000
    assert t.record_every == 100_000  # 0.1 s


@given(
    steps=st.integers(1, 5000),
    every=st.integers(1, 5000),
)
@settings(max_examples=200, deadline=None)
def test_record_every_is_the_largest_divisor_of_the_step_count(steps, every):
    every = min(every, steps)
    t = TimeSection(duration=steps * 0.01, step=0.01, output_interval=every * 0.01)
    assert t.record_every == largest_divisor_up_to(steps, every)


def test_record_every_is_bounded_for_huge_prime_step_counts():
    # 10_000_019 steps (a prime): the largest divisor below 1e6 is 1, found without a
    # million trial divisions
    t = TimeSection(duration=100_000.19, step=0.01, output_interval=10_000.0)
    assert t.steps == 10_000_019
    assert t.record_every == 1


def scenario(**fields) -> Scenario:
    return Scenario.model_validate({"time": {"duration": 10}, **fields})


def test_a_million_members_is_refused_with_the_fields_and_the_estimate():
    big = scenario(time={"duration": 1}, ensemble={"members": 1_000_000})
    size = estimate(big)
    assert size.members == 1_000_000 and size.samples == 11
    assert size.bytes > memory_limit()
    with pytest.raises(RunTooLarge) as info:
        check_size(big, source="big.yaml")
    message = str(info.value)
    for words in ("big.yaml", "ensemble.members", "time.duration", "GiB", "--allow-large"):
        assert words in message
    assert check_size(big, allow_large=True).members == 1_000_000


def test_a_run_of_too_many_member_steps_is_refused_even_when_it_records_little():
    long = scenario(time={"duration": 3e7, "step": 0.001, "output_interval": 1e6}, record=[])
    assert estimate(long).bytes < 2**20
    with pytest.raises(RunTooLarge, match="member-steps"):
        check_size(long)


def test_the_estimate_counts_recorded_columns_and_samples():
    small = scenario(time={"duration": 10, "step": 0.01}, record=["states"])
    size = estimate(small)
    assert (size.steps, size.samples, size.columns) == (1000, 101, 12)
    assert size.bytes == (2 * 101 * 12 + PER_MEMBER) * 8


BUNDLED = sorted(
    p
    for p in (ROOT / "scenarios").rglob("*.yaml")
    if "campaigns" not in p.parts and "controllers" not in p.parts  # not scenarios
)


@pytest.mark.parametrize("path", BUNDLED, ids=lambda p: p.name)
def test_every_bundled_scenario_is_within_the_limits(path):
    from fdc_cli.formats.scenario_file import read_scenario

    check_size(read_scenario(path).scenario)
