"""Stability margins of a loop transfer function L(s) (negative feedback: the loop closes
with u = −L u), by python-control's `stability_margins`.

    margins = loop_margins(model)          # model: a SISO LinearModel of L(s)
    margins.gain_margin_db, margins.phase_margin_deg, margins.delay_margin, margins.to_dict()
    response = loop_response(model)        # L(jω) on a frequency grid (for plots)

Gain margin: 1/|L| where the phase of L crosses −180° (the phase crossover); phase margin:
180° + arg L where |L| crosses 1 (the gain crossover); delay margin: the phase margin [rad]
divided by the gain-crossover frequency, the smallest pure time delay that destabilises the
loop (over every gain crossover: a delay only adds phase lag). Where several crossovers exist
the smallest margins are reported (python-control's rule); a margin without its crossover is
infinite. The margins say how far the loop is from instability when its closed loop is
stable; they do not say whether it is (see the closed-loop modes, `fdc linearize --scenario`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .linearize import LinearModel

#: phase crossovers where |L| is below 1/MAX_GAIN_MARGIN (or above it) count as none: a gain
#: margin beyond 100 dB is infinite in practice, and such crossovers are where the loop's
#: response is below the accuracy of its linearisation (or of the polynomial method)
MAX_GAIN_MARGIN = 1e5


@dataclass(frozen=True)
class LoopMargins:
    """The margins of one loop (SI: rad/s, s; the phase in degrees; the gain margin both as a
    factor and in dB). Infinite margins are math.inf; a crossover that does not exist is None."""

    loop: str
    gain_margin: float  # factor by which the loop gain may grow (inf: no phase crossover)
    phase_crossover: float | None  # [rad/s] where arg L = −180°
    phase_margin_deg: float  # [deg] (inf: no gain crossover)
    gain_crossover: float | None  # [rad/s] where |L| = 1
    delay_margin: float  # [s] (inf: no gain crossover)
    notes: tuple[str, ...] = ()

    @property
    def gain_margin_db(self) -> float:
        if self.gain_margin <= 0.0:
            return -math.inf
        return math.inf if math.isinf(self.gain_margin) else 20.0 * math.log10(self.gain_margin)

    def to_dict(self) -> dict:
        """JSON-ready: infinite margins as the string "inf", missing crossovers as None."""

        def value(x):
            if x is None:
                return None
            return ("inf" if x > 0 else "-inf") if math.isinf(x) else float(x)

        return {
            "loop": self.loop,
            "gain_margin": value(self.gain_margin),
            "gain_margin_db": value(self.gain_margin_db),
            "phase_crossover_rad_s": value(self.phase_crossover),
            "phase_margin_deg": value(self.phase_margin_deg),
            "gain_crossover_rad_s": value(self.gain_crossover),
            "delay_margin_s": value(self.delay_margin),
            "notes": list(self.notes),
        }


def _single_loop(model: LinearModel) -> None:
    if len(model.inputs) != 1 or len(model.outputs) != 1:
        raise ValueError(
            f"margins need a single loop (one input, one output); the model has "
            f"{len(model.inputs)} inputs and {len(model.outputs)} outputs"
        )


def loop_margins(model: LinearModel, name: str | None = None) -> LoopMargins:
    """The gain, phase and delay margins of the SISO loop transfer function `model` (L(s),
    negative-feedback convention, as fdc_cli.simulation.loops.broken_loop returns it).

    The gain and phase margins are python-control's, the smallest over the crossovers (gain
    margins beyond MAX_GAIN_MARGIN, 100 dB, left out as infinite). The phase margin is
    180° + arg L wrapped to (−180°, 180°]: negative where a phase *lead* of that size
    reaches −1 (e.g. where |L| crosses 1 about a lightly damped mode). A delay only adds lag,
    so the delay margin is the smallest over all gain crossovers of the lag that reaches −1
    there (the phase margin modulo 360°) over the crossover frequency.
    """
    import control

    _single_loop(model)
    system = model.to_statespace()
    with np.errstate(all="ignore"):  # the polynomial method meets poles at ω = 0
        gms, pms, _, wpcs, wgcs, _ = control.stability_margins(system, returnall=True)
    gain, phase_crossover = _smallest(
        [(float(g), float(w)) for g, w in zip(np.atleast_1d(gms), np.atleast_1d(wpcs))
         if 1.0 / MAX_GAIN_MARGIN < g < MAX_GAIN_MARGIN and math.isfinite(w)],
        lambda g: abs(math.log(g)),
    )  # fmt: skip
    crossings = [(float(p), float(w)) for p, w in zip(np.atleast_1d(pms), np.atleast_1d(wgcs))
                 if math.isfinite(p) and math.isfinite(w)]  # fmt: skip
    phase, gain_crossover = _smallest(crossings, abs)
    delays = [math.radians(p % 360.0) / w for p, w in crossings if w > 0.0]
    return LoopMargins(
        loop=name or model.info.get("broken_loop") or model.outputs[0],
        gain_margin=gain,
        phase_crossover=phase_crossover,
        phase_margin_deg=phase,
        gain_crossover=gain_crossover,
        delay_margin=min(delays, default=math.inf),
        notes=_notes(model, gain_crossover),
    )


def _smallest(margins: list[tuple[float, float]], size) -> tuple[float, float | None]:
    """(margin, frequency) of the smallest margin by `size` (python-control's choice among
    its crossovers), or (inf, None) without one."""
    if not margins:
        return math.inf, None
    return min(margins, key=lambda item: size(item[0]))


def _notes(model: LinearModel, gain_crossover: float | None) -> tuple[str, ...]:
    rate = model.info.get("sample_rate_hz")
    if not rate:
        return ()
    lag = ""
    if gain_crossover:
        lag = f" ({math.degrees(gain_crossover / (2.0 * rate)):.1f} deg at the gain crossover)"
    return (
        f"the controller samples at {rate:g} Hz: these are the margins of its continuous "
        f"design; the sample-and-hold adds a phase lag of about ωT/2{lag}, not included",
    )


@dataclass(frozen=True)
class LoopResponse:
    """L(jω) of one loop on a frequency grid [rad/s]."""

    loop: str
    omega: np.ndarray
    response: np.ndarray  # complex

    @property
    def magnitude_db(self) -> np.ndarray:
        with np.errstate(divide="ignore"):
            return 20.0 * np.log10(np.abs(self.response))

    @property
    def phase_deg(self) -> np.ndarray:
        """The phase, unwrapped along ω and shifted by whole turns so that it starts within
        (−360°, 0°] — the usual range of a loop transfer function's phase."""
        phase = np.degrees(np.unwrap(np.angle(self.response)))
        if phase.size:
            phase = phase - 360.0 * np.ceil(phase[0] / 360.0)
        return phase


def loop_response(model: LinearModel, omega=None, margins: LoopMargins | None = None):
    """L(jω) by python-control's frequency_response, on `omega` [rad/s] (default: 1e-3 to
    1e3 rad/s, widened to two decades around the crossovers of `margins`)."""
    import control

    _single_loop(model)
    if omega is None:
        low, high = -3.0, 3.0
        if margins is not None:
            found = [w for w in (margins.gain_crossover, margins.phase_crossover) if w]
            if found:
                low = min(low, math.log10(min(found)) - 2.0)
                high = max(high, math.log10(max(found)) + 2.0)
        omega = np.logspace(low, high, 1000)
    omega = np.asarray(omega, dtype=float)
    data = control.frequency_response(model.to_statespace(), omega)
    response = np.asarray(data.complex, dtype=complex).reshape(-1)
    return LoopResponse(margins.loop if margins else model.outputs[0], omega, response)


__all__ = ["LoopMargins", "LoopResponse", "loop_margins", "loop_response"]
