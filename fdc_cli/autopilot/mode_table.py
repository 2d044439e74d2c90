"""The autopilot's modes: the one table of their names, codes, aliases and phases (spec 07 §7.2).

A mode's code is its position in its axis's table (0: the axis is off); the layout's mode
constants (layout.PAH, ...), the scenario schema's allowed names, the descriptions of the
recorded mode signals and the labels of the mode-change log all derive from these tables.
A mode with a capture has two phases: phase 0 (armed, or ALS climbing) and phase 1 (coupled,
or ALS captured into ALH); the others have one.

Adding a mode: its row here (code, scenario name and aliases, their validation, the navaid it
needs, the signal descriptions and the log labels follow); in layout.py a constant of its
code for the kernels, and where it needs them its ymod flag, reference channel, header
parameters, filter states and capture flag; its engagement, mode vectors and capture in
modes.py; its law in symmetric.py or asymmetric.py; its parameters and initial filter
states in encode.py; a new reference field in schema.py; docs/autopilot.md; its tests.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Mode:
    """One autopilot mode of an axis."""

    name: str
    description: str
    phases: tuple[str, str] | None = None  # labels of phase 0 and 1 (modes with a capture)
    aliases: tuple[str, ...] = ()  # other names accepted in scenarios
    needs: str | None = None  # the navaid it reads: "ils" or "vor" (checked in the schema)


OFF = "off"

SYMMETRIC = (
    Mode(OFF, "symmetric axis off"),
    Mode("PAH", "pitch attitude hold"),
    Mode("ALH", "altitude hold"),
    Mode("ALS", "altitude select", ("climbing", "captured")),
    Mode("GS", "glideslope", ("armed", "coupled"), needs="ils"),
    Mode("GA", "go-around"),
)

ASYMMETRIC = (
    Mode(OFF, "asymmetric axis off"),
    Mode("RAH", "roll attitude hold"),
    Mode("HH", "heading hold/select", aliases=("HS",)),
    Mode("NAV", "VOR radial", ("armed", "coupled"), needs="vor"),
    Mode("LOC", "localizer", ("armed", "coupled"), needs="ils"),
)

AXES = {"symmetric": SYMMETRIC, "asymmetric": ASYMMETRIC}


def codes(table: tuple[Mode, ...]) -> dict[str, int]:
    """{name or alias: code} of the modes of an axis that can be engaged (not `off`)."""
    out = {}
    for code, mode in enumerate(table):
        if mode.name != OFF:
            out.update({name: code for name in (mode.name, *mode.aliases)})
    return out


def needing(aid: str) -> tuple[str, ...]:
    """Names of the modes that read the navaid `aid` ("ils", "vor"), asymmetric first."""
    return tuple(m.name for m in (*ASYMMETRIC, *SYMMETRIC) if m.needs == aid)


def code_list(table: tuple[Mode, ...]) -> str:
    """'0 off, 1 PAH, 2 ALH, ...': the codes of an axis, for signal descriptions."""
    return ", ".join(f"{code} {mode.name}" for code, mode in enumerate(table))


def engageable(table: tuple[Mode, ...]) -> str:
    """'RAH, HH/HS, NAV, LOC': the modes of an axis as a scenario names them."""
    return ", ".join("/".join((m.name, *m.aliases)) for m in table if m.name != OFF)


def label(table: tuple[Mode, ...], code: float, phase: float) -> str:
    """'GS armed', 'ALS captured', 'PAH': a mode with its phase where it has one."""
    mode = table[int(code)]
    return mode.name if mode.phases is None else f"{mode.name} {mode.phases[int(phase != 0)]}"
