"""The `control:` section of a scenario: your own flight-control laws as named blocks.

    control:
      sample_rate_hz: 50          # optional: a discrete flight-control computer
      references:
        theta_ref: {initial: trim theta, pieces: [{type: step, start: 5, amplitude_deg: 2}]}
      blocks:
        theta_err: {type: sum, inputs: [theta_ref, -theta]}
        pitch_pid: {type: pid, input: theta_err, kp: -2.5, ki: -0.4}
      outputs: {deltae: pitch_pid}          # added to the trim and pilot inputs
      actuators: {deltae: {type: first_order, time_constant: 0.05, rate_limit_deg_s: 30}}

Blocks are wired by signal names: the aircraft's states, inputs, derivatives and outputs
(docs/signals.md), the body-axis wind, `t`, the references and the other blocks; a leading
`-` negates a signal. SI units and radians; fields ending in `_deg` are degrees. The graph is
checked in `fdc_cli.control.graph` (unknown names, algebraic loops, wiring).
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from ..fields import Number, Positive, Strict
from ..simulation.pilot_inputs.schema import InputPiece
from .blocks import Block, Pair, SignalName, pair_si, scalar_si


class Reference(Strict):
    """A reference signal: an initial value plus pilot-input pieces (docs/scenario-file.md)."""

    initial: Number | str = Field(
        0.0, description="the value at t = 0 (SI), or 'trim NAME': NAME's value at the start"
    )
    initial_deg: Number | None = Field(None, description="the value at t = 0 [deg]")
    pieces: list[InputPiece] = Field(
        default_factory=list, description="pieces added to the initial value (inputs section)"
    )
    units: str | None = Field(None, description="units (default: those of the trim signal)")

    @model_validator(mode="after")
    def _check(self):
        if self.initial_deg is not None and self.initial != 0.0:
            raise ValueError("give initial or initial_deg, not both")
        if isinstance(self.initial, str) and not self.initial.startswith("trim "):
            raise ValueError(
                f"initial: a number or 'trim NAME' (e.g. 'trim theta'), got {self.initial!r}"
            )
        if any(p.type == "table" and p.file is not None for p in self.pieces):
            raise ValueError("reference pieces take inline tables (time and value), not files")
        return self

    @property
    def trim_signal(self) -> str | None:
        return self.initial[5:].strip() if isinstance(self.initial, str) else None


class Actuator(Strict):
    """An actuator between a control output and the aircraft input (its own states)."""

    type: Literal["first_order", "second_order"] = Field("first_order")
    time_constant: Positive | None = Field(None, description="first order: T [s]")
    natural_frequency_hz: Positive | None = Field(None, description="second order: ω/2π [Hz]")
    damping: Positive | None = Field(None, description="second order: ζ")
    rate_limit: Positive | None = Field(None, description="largest rate [units/s]")
    rate_limit_deg_s: Positive | None = Field(None, description="largest rate [deg/s]")
    limits: Pair | None = Field(None, description="[low, high] of the increment it adds")
    limits_deg: Pair | None = Field(None, description="[low, high] of the increment [deg]")

    @model_validator(mode="after")
    def _check(self):
        if self.type == "first_order" and self.time_constant is None:
            raise ValueError("a first-order actuator needs time_constant")
        if self.type == "second_order" and (
            self.natural_frequency_hz is None or self.damping is None
        ):
            raise ValueError("a second-order actuator needs natural_frequency_hz and damping")
        scalar_si(self, "rate_limit", "rate_limit_deg_s", "the rate limit", required=False)
        pair_si("limits", "limits_deg", "the actuator's limits", self)
        return self

    @property
    def rate_si(self) -> float | None:
        return scalar_si(self, "rate_limit", "rate_limit_deg_s", "the rate limit", required=False)

    @property
    def bounds(self):
        return pair_si("limits", "limits_deg", "the actuator's limits", self)


class ControlSection(Strict):
    """Flight-control laws: references, blocks wired by signal names, outputs to the
    aircraft's inputs, actuators; continuous, or discrete at sample_rate_hz."""

    description: str = Field("", description="what the control laws do")
    file: str | None = Field(
        None,
        description="a controller file (this section on its own, YAML or TOML, relative to the "
        "scenario); fields given here as well override the file's",
    )
    sample_rate_hz: Positive | None = Field(
        None,
        description="a discrete flight-control computer at this rate (the step a whole "
        "fraction of its period); absent: continuous",
    )
    discretisation: Literal["tustin", "zoh"] = Field(
        "tustin", description="how linear blocks are discretised at the sample rate"
    )
    start: Literal["steady", "zero"] = Field(
        "steady",
        description="steady: filter states start in equilibrium with their inputs at t = 0; "
        "zero: at zero",
    )
    references: dict[str, Reference] = Field(default_factory=dict, description="by name")
    blocks: dict[str, Block] = Field(default_factory=dict, description="by name")
    outputs: dict[str, SignalName] = Field(
        default_factory=dict,
        description="aircraft input -> the block or reference whose value is added to it",
    )
    actuators: dict[str, Actuator] = Field(
        default_factory=dict, description="aircraft input -> its actuator"
    )

    @model_validator(mode="after")
    def _check(self):
        from .graph import check_control

        if self.file is not None:  # fdc_cli.formats merges the file in before validation
            raise ValueError(
                f"file: the controller file {self.file!r} was not read; read scenarios with "
                "fdc_cli.formats.scenario_file.read_scenario or fdc_cli.simulate"
            )
        check_control(self)
        return self
