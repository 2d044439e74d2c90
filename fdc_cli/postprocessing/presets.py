"""The figure presets of `fdc plot --preset` (FDC's four RESPLOT figures and more): which
signals each figure shows."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from .runs import RunsLike, as_runs
from .selection import select_signals


@dataclass(frozen=True)
class FigureSpec:
    """One figure of a preset: a title and the signals (names or globs) it shows."""

    title: str
    signals: tuple[str, ...]


FDC_FIGURES = (
    FigureSpec("airspeed, angle of attack, sideslip, altitude", ("V", "alpha", "beta", "H")),
    FigureSpec("body rates", ("p", "q", "r")),
    FigureSpec("attitude", ("psi", "theta", "phi")),
    FigureSpec(
        "controls and wind",
        ("deltae", "deltaa", "deltar", "wind/uw", "wind/vw", "wind/ww"),
    ),
)

PRESETS: dict[str, tuple[FigureSpec, ...]] = {
    "fdc": FDC_FIGURES,
    "longitudinal": (
        FigureSpec(
            "longitudinal motion",
            # the engine input: the Beaver's pz, the F-16's throttle (a missing one is left out)
            ("V", "alpha", "q", "theta", "H", "outputs/gamma", "deltae", "pz", "throttle"),
        ),
    ),
    "lateral": (
        FigureSpec(
            "lateral motion",
            ("beta", "p", "r", "phi", "psi", "outputs/Ay", "deltaa", "deltar"),
        ),
    ),
    "controls": (FigureSpec("controls", ("inputs/*",)),),
    "airdata": (
        FigureSpec(
            "air data",
            (
                "V",
                "outputs/Vc",
                "outputs/Ve",
                "outputs/M",
                "outputs/qdyn",
                "outputs/rho",
                "alpha",
                "beta",
            ),
        ),
    ),
    "wind": (
        FigureSpec("wind", ("wind/*",)),
        FigureSpec("turbulence", ("turbulence/*", "turbulence/*/*")),
    ),
    "navigation": (FigureSpec("navigation", ("navigation/*", "navigation/*/*")),),
    "autopilot": (
        FigureSpec(
            "autopilot modes, references and response",
            ("autopilot/sym_mode", "autopilot/sym_phase", "autopilot/asym_mode",
             "autopilot/asym_phase", "autopilot/loc_captured", "autopilot/gs_captured",
             "autopilot/nav_captured", "autopilot/alt_captured",
             "theta", "autopilot/theta_ref", "H", "autopilot/H_ref", "phi", "autopilot/phi_ref",
             "psi", "autopilot/psi_ref"),
        ),
        FigureSpec(
            "autopilot commands and actuators",
            ("autopilot/cmd_e", "autopilot/act_in_e", "autopilot/ddeltae_ap",
             "autopilot/cmd_a", "autopilot/act_in_a", "autopilot/ddeltaa_ap",
             "autopilot/cmd_r", "autopilot/act_in_r", "autopilot/ddeltar_ap"),
        ),
    ),
    "control": (
        FigureSpec(
            "control laws: references and responses",
            ("control/*_ref", "theta", "H", "phi", "psi", "V"),
        ),
        FigureSpec("control laws: commands and applied increments",
                   ("control/*_command", "control/*_applied")),
        FigureSpec("control laws: block outputs", ("control/*",)),
    ),
    "approach": (
        FigureSpec(
            "approach: beams, modes, flight path",
            ("navigation/*/i_loc", "navigation/*/i_gs", "autopilot/sym_mode",
             "autopilot/asym_mode", "H", "V", "phi", "deltae"),
        ),
    ),
}  # fmt: skip


PRESET_SUMMARIES = {
    "fdc": "FDC's four figures (the default)",
    "longitudinal": "V α q θ H γ δe pz (or throttle)",
    "lateral": "β p r φ ψ Ay δa δr",
    "controls": "every input",
    "airdata": "V Vc Ve M qdyn ρ α β",
    "wind": "wind and turbulence",
    "navigation": "ILS, VOR and DME signals",
    "autopilot": "modes and captures, references over the response, commands and actuators",
    "control": "your control laws: references over responses, commands, blocks",
    "approach": "ILS currents, modes, height, airspeed, bank, elevator",
}


def _specs(preset: str | Sequence[FigureSpec]) -> Sequence[FigureSpec]:
    if isinstance(preset, str):
        if preset not in PRESETS:
            raise KeyError(f"no preset {preset!r}; presets: {', '.join(PRESETS)}")
        return PRESETS[preset]
    return preset


def available_specs(runs: RunsLike, preset: str | Sequence[FigureSpec]) -> list[FigureSpec]:
    """The figures of a preset that have at least one signal in the (first) results."""
    first = as_runs(runs)[0].results
    specs = [s for s in _specs(preset) if select_signals(first, s.signals, strict=False)]
    if not specs:
        name = preset if isinstance(preset, str) else "the figures"
        raise KeyError(f"none of the signals of {name} is in the results")
    return specs
