"""The size of a run, estimated from its scenario before anything is allocated.

`estimate(scenario)` counts the member-steps and the bytes of the largest arrays a run holds
(the recorded samples, kept twice while the results are assembled, the turbulence's white
noise, and the members' states: a few vectors each); `check_size` refuses a run that would
not fit in memory or would take days, with a message naming the fields that set its size,
unless `allow_large` confirms it.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from ..errors import UsageError
from .layout import group_columns
from .recording import recorded_groups
from .scenario import RECORD_GROUPS, Scenario

#: more member-steps than this (days of computing) need confirming
MAX_MEMBER_STEPS = 10_000_000_000
#: the memory assumed when the machine's cannot be read [bytes]
DEFAULT_MEMORY = 8 * 2**30
FLOAT = 8  # bytes of a float64
#: floats held per member besides the records and noise (state, its history, the encoded
#: inputs, wind and controller): a generous round figure
PER_MEMBER = 4096


@dataclass(frozen=True)
class RunSize:
    """What a run of a scenario holds: members, steps, recorded samples and bytes."""

    members: int
    steps: int
    samples: int  # recorded samples per member
    columns: int  # recorded signals per sample
    bytes: int  # the largest arrays of the run (records twice, white noise, states)

    @property
    def member_steps(self) -> int:
        return self.members * self.steps

    @property
    def file_bytes(self) -> int:
        """The recorded samples' bytes in an uncompressed results file."""
        return self.members * self.samples * self.columns * FLOAT


def estimate(scenario: Scenario) -> RunSize:
    """The size of a run of `scenario` (control-law signals and navigation not counted)."""
    t = scenario.time
    members = scenario.ensemble.members if scenario.ensemble else 1
    steps = t.steps
    samples = steps // t.record_every + 1
    record = recorded_groups(scenario)
    columns = sum(len(group_columns(g)) for g in RECORD_GROUPS if g in record)
    noise = 0
    if scenario.turbulence is not None:
        sample = scenario.turbulence.noise_sample_time or t.step
        every = 1 if scenario.turbulence.fdc_noise else max(1, round(sample / t.step))
        noise = members * (steps // every + 2) * 3
    total = (2 * members * samples * columns + noise + members * PER_MEMBER) * FLOAT
    return RunSize(members, steps, samples, columns, total)


def memory_limit() -> int:
    """Half the machine's physical memory [bytes] (DEFAULT_MEMORY when unknown)."""
    try:
        memory = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, OSError, ValueError):
        memory = DEFAULT_MEMORY
    return (memory if memory > 0 else DEFAULT_MEMORY) // 2


class RunTooLarge(UsageError):
    """A run that would not fit in memory or would take days; the message gives the estimate
    and the fields that set it."""


def check_size(scenario: Scenario, allow_large: bool = False, source: str = "") -> RunSize:
    """The run's estimated size; RunTooLarge when it exceeds the limits and not allow_large.

    source: the scenario file, named in the message.
    """
    size = estimate(scenario)
    limit = memory_limit()
    if allow_large or (size.bytes <= limit and size.member_steps <= MAX_MEMBER_STEPS):
        return size
    t = scenario.time
    what = (
        f"{size.members:,} member{'s' if size.members > 1 else ''} (ensemble.members) × "
        f"{size.steps:,} steps (time.duration {t.duration:g} s / time.step {t.step:g} s)"
    )
    if size.bytes > limit:
        reason = (
            f"needs about {format_bytes(size.bytes)} of memory for {size.samples:,} samples of "
            f"{size.columns} signals per member (time.output_interval, record), more than "
            f"the {format_bytes(limit)} allowed (half this machine's memory)"
        )
    else:
        reason = f"is more than {MAX_MEMBER_STEPS:,} member-steps (days of computing)"
    where = f"{source}: " if source else ""
    raise RunTooLarge(
        f"{where}the run is too large: {what} {reason}; shorten time.duration, lengthen "
        "time.step or time.output_interval, record fewer groups or run fewer members "
        "(--allow-large runs it anyway)"
    )


def format_bytes(count: float) -> str:
    """1536 -> '1.5 KiB'."""
    for unit in ("bytes", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if count < 1024 or unit == "PiB":
            return f"{count:.3g} {unit}" if unit != "bytes" else f"{count:.0f} bytes"
        count /= 1024
    return f"{count:.3g} PiB"  # pragma: no cover
