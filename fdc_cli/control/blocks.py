"""The block types of a control section: one pydantic model each (fields, units, checks).

`BLOCK_MODELS` lists them; `Block` is their union on `type`. SI units and radians; fields
ending in `_deg` are degrees. The math of each block: block_kernels.py; the reference page
docs/control-blocks.md is generated from these models.
"""

from __future__ import annotations

from typing import Annotated, ClassVar, Literal, Union

from pydantic import Field, model_validator

from ..fields import NonNegative, Number, Positive, Strict, one_of
from ..units import DEG

Pair = Annotated[list[Number], Field(min_length=2, max_length=2)]
SignalName = Annotated[str, Field(min_length=1, description="a signal name; '-name' negates it")]


def pair_si(si, deg, what: str, block) -> tuple[float, float] | None:
    """(low, high) in SI from a field pair such as limits / limits_deg; ValueError if both."""
    one_of(block, (si, deg), what)
    value = getattr(block, si)
    if value is None and getattr(block, deg) is not None:
        value = [v * DEG for v in getattr(block, deg)]
    if value is None:
        return None
    if not value[0] < value[1]:
        raise ValueError(f"{what}: the lower limit must be below the upper one (got {value})")
    return float(value[0]), float(value[1])


def scalar_si(block, si: str, deg: str, what: str, required: bool = True) -> float | None:
    """One value in SI from a field and its _deg twin."""
    given = one_of(block, (si, deg), what, required=required)
    if given is None:
        return None
    return float(getattr(block, si)) if given == si else float(getattr(block, deg)) * DEG


class _Block(Strict):
    units: str | None = Field(
        None, description="units of the output, recorded with it (default: inferred)"
    )
    description: str = Field("", description="what the block does")

    def signal_inputs(self) -> list[str]:
        """The signal names the block reads, as written (with a '-' sign)."""
        return [self.input]

    #: whether the output depends directly on the inputs (no state in between)
    feedthrough: ClassVar[bool] = True


class _WithScalar(_Block):
    """A block with one required value given in SI or in degrees (`SCALAR`: the SI field,
    its degree twin and what the value is, for messages); `value_si` is it in SI."""

    SCALAR: ClassVar[tuple[str, str, str]] = ("", "", "")

    @model_validator(mode="after")
    def _check_scalar(self):
        scalar_si(self, *self.SCALAR)
        return self

    @property
    def value_si(self) -> float:
        return scalar_si(self, *self.SCALAR)


class GainBlock(_Block):
    """y = gain · u."""

    type: Literal["gain"]
    input: SignalName
    gain: Number = Field(description="the gain (output units per input unit)")


class SumBlock(_Block):
    """y = Σ ± u_i + bias."""

    type: Literal["sum"]
    inputs: list[SignalName] = Field(min_length=1, description="signals added; '-name' subtracts")
    bias: Number = Field(0.0, description="a constant added")

    def signal_inputs(self):
        return list(self.inputs)


class ProductBlock(_Block):
    """y = Π u_i."""

    type: Literal["product"]
    inputs: list[SignalName] = Field(min_length=2, description="signals multiplied")

    def signal_inputs(self):
        return list(self.inputs)


class PolynomialBlock(_Block):
    """y = c0 + c1·u + c2·u² + … (e.g. a gain scheduled as a polynomial in V)."""

    type: Literal["polynomial"]
    input: SignalName
    coefficients: list[Number] = Field(min_length=1, description="c0, c1, c2, … (ascending)")


#: the functions of the `function` block
FUNCTIONS = ("sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "exp", "log",
             "sqrt", "abs", "sign", "square", "reciprocal")  # fmt: skip


class FunctionBlock(_Block):
    """y = f(u) for a function of FUNCTIONS (reciprocal: 1/u, square: u²)."""

    type: Literal["function"]
    input: SignalName
    function: Literal[FUNCTIONS] = Field(description="the function applied")


class IntegratorBlock(_Block):
    """ẏ = gain · u, held within the limits (a clamped integrator)."""

    type: Literal["integrator"]
    input: SignalName
    gain: Number = Field(1.0, description="the gain on the input")
    initial: Number = Field(0.0, description="the output at t = 0")
    limits: Pair | None = Field(None, description="[low, high] of the output")
    limits_deg: Pair | None = Field(None, description="[low, high] of the output [deg]")
    feedthrough: ClassVar[bool] = False

    @model_validator(mode="after")
    def _check(self):
        bounds = pair_si("limits", "limits_deg", "the integrator's limits", self)
        if bounds is not None and not bounds[0] <= self.initial <= bounds[1]:
            raise ValueError(f"initial {self.initial:g} lies outside the limits {list(bounds)}")
        return self

    @property
    def bounds(self):
        return pair_si("limits", "limits_deg", "the integrator's limits", self)


class PIDBlock(_Block):
    """Parallel PID: y = kp e + ki ∫e + kd · s/(τ s + 1) e, limited, with anti-windup."""

    type: Literal["pid"]
    input: SignalName = Field(description="the error signal e")
    kp: Number = Field(0.0, description="proportional gain")
    ki: Number = Field(0.0, description="integral gain [1/s]")
    kd: Number = Field(0.0, description="derivative gain [s]")
    derivative_filter_hz: Positive | None = Field(
        None, description="corner frequency of the derivative's filter [Hz], τ = 1/(2π f)"
    )
    output_limits: Pair | None = Field(None, description="[low, high] of the output")
    output_limits_deg: Pair | None = Field(None, description="[low, high] of the output [deg]")
    anti_windup: Literal["clamping", "back_calculation", "none"] = Field(
        "clamping",
        description="clamping: the integral stops while the output is limited and the error "
        "drives it further; back_calculation: the integral is driven back by "
        "(limited - unlimited) / tracking_time_constant",
    )
    tracking_time_constant: Positive | None = Field(
        None, description="back-calculation time constant [s] (default √(Ti Td), or Ti)"
    )

    @model_validator(mode="after")
    def _check(self):
        if self.kd != 0.0 and self.derivative_filter_hz is None:
            raise ValueError("kd needs derivative_filter_hz: an unfiltered derivative is improper")
        pair_si("output_limits", "output_limits_deg", "the PID's output limits", self)
        return self

    @property
    def bounds(self):
        return pair_si("output_limits", "output_limits_deg", "the PID's output limits", self)

    @property
    def tracking(self) -> float:
        """The back-calculation time constant [s]."""
        if self.tracking_time_constant is not None:
            return self.tracking_time_constant
        if self.ki == 0.0 or self.kp == 0.0:
            return 1.0
        ti = abs(self.kp / self.ki)
        td = abs(self.kd / self.kp)
        return (ti * td) ** 0.5 if td > 0 else ti


class TransferFunctionBlock(_Block):
    """y = num(s)/den(s) u, coefficients in descending powers of s."""

    type: Literal["transfer_function"]
    input: SignalName
    num: list[Number] = Field(min_length=1, description="numerator coefficients")
    den: list[Number] = Field(min_length=1, description="denominator coefficients")


class StateSpaceBlock(_Block):
    """ẋ = A x + B u, y = C x + D u; u: the inputs in order, one output."""

    type: Literal["state_space"]
    inputs: list[SignalName] = Field(min_length=1, description="the inputs u, in order")
    A: list[list[Number]] = Field(description="n × n")
    B: list[list[Number]] = Field(description="n × m (m inputs)")
    C: list[Number] = Field(description="1 × n")
    D: list[Number] | None = Field(None, description="1 × m (default zero)")

    def signal_inputs(self):
        return list(self.inputs)


class LeadLagBlock(_Block):
    """y = gain (T_lead s + 1)/(T_lag s + 1) u."""

    type: Literal["lead_lag"]
    input: SignalName
    lead_time_constant: NonNegative = Field(description="T_lead [s]")
    lag_time_constant: Positive = Field(description="T_lag [s]")
    gain: Number = Field(1.0, description="the static gain")


class WashoutBlock(_Block):
    """y = gain T s/(T s + 1) u: passes changes, removes the steady part."""

    type: Literal["washout"]
    input: SignalName
    time_constant: Positive = Field(description="T [s]")
    gain: Number = Field(1.0, description="the high-frequency gain")


class FirstOrderBlock(_Block):
    """y = gain/(T s + 1) u (a first-order lag, low-pass filter)."""

    type: Literal["first_order", "lag", "low_pass"]
    input: SignalName
    time_constant: Positive | None = Field(None, description="T [s]")
    cutoff_hz: Positive | None = Field(None, description="corner frequency [Hz], T = 1/(2π f)")
    gain: Number = Field(1.0, description="the static gain")

    @model_validator(mode="after")
    def _check(self):
        one_of(self, ("time_constant", "cutoff_hz"), "the filter", required=True)
        return self


class SecondOrderBlock(_Block):
    """y = gain ω²/(s² + 2ζω s + ω²) u."""

    type: Literal["second_order"]
    input: SignalName
    natural_frequency_hz: Positive = Field(description="ω/2π [Hz]")
    damping: Positive = Field(description="ζ")
    gain: Number = Field(1.0, description="the static gain")


class SaturationBlock(_Block):
    """y = u held within [low, high]."""

    type: Literal["saturation"]
    input: SignalName
    limits: Pair | None = Field(None, description="[low, high]")
    limits_deg: Pair | None = Field(None, description="[low, high] [deg]")

    @model_validator(mode="after")
    def _check(self):
        if self.bounds is None:
            raise ValueError("give limits or limits_deg")
        return self

    @property
    def bounds(self):
        return pair_si("limits", "limits_deg", "the saturation's limits", self)


class RateLimitBlock(_WithScalar):
    """y follows u at most at the given rate (continuous: ẏ = clip((u - y)/T, ±rate))."""

    type: Literal["rate_limit"]
    SCALAR: ClassVar[tuple[str, str, str]] = ("rate", "rate_deg_s", "the rate limit")
    input: SignalName
    rate: Positive | None = Field(None, description="the largest rate [units/s]")
    rate_deg_s: Positive | None = Field(None, description="the largest rate [deg/s]")
    time_constant: Positive | None = Field(
        None,
        description="continuous controllers: the tracking lag within the rate limit [s] "
        "(default: the integration step, the fastest lag the integrator follows)",
    )
    feedthrough: ClassVar[bool] = False


class DeadZoneBlock(_WithScalar):
    """y = 0 within ±width, u ∓ width outside."""

    type: Literal["dead_zone"]
    SCALAR: ClassVar[tuple[str, str, str]] = ("width", "width_deg", "the dead zone")
    input: SignalName
    width: NonNegative | None = Field(None, description="half-width of the dead zone")
    width_deg: NonNegative | None = Field(None, description="half-width [deg]")


class Condition(Strict):
    """A condition on a signal: above or below a threshold."""

    signal: SignalName
    above: Number | None = Field(None, description="true while the signal exceeds this")
    below: Number | None = Field(None, description="true while the signal is below this")
    above_deg: Number | None = Field(None, description="the same threshold in deg")
    below_deg: Number | None = Field(None, description="the same threshold in deg")

    @model_validator(mode="after")
    def _check(self):
        one_of(self, ("above", "below", "above_deg", "below_deg"), "the condition", True)
        return self

    @property
    def threshold(self) -> tuple[float, bool]:
        """(threshold SI, whether true above it)."""
        for name, factor in (
            ("above", 1.0),
            ("below", 1.0),
            ("above_deg", DEG),
            ("below_deg", DEG),
        ):
            value = getattr(self, name)
            if value is not None:
                return value * factor, name.startswith("above")
        raise AssertionError("validated")


class SwitchBlock(_Block):
    """y = when_true while the condition holds, else when_false; latched: when_true from the
    first time it holds."""

    type: Literal["switch"]
    condition: Condition
    when_true: SignalName = Field(description="the signal passed while the condition holds")
    when_false: SignalName = Field(description="the signal passed otherwise")
    latch: bool = Field(False, description="once true, stays true (a capture)")

    def signal_inputs(self):
        return [self.condition.signal, self.when_true, self.when_false]


class LookupBlock(_Block):
    """y = table(u) or table(u1, u2): linear interpolation, the end values outside."""

    type: Literal["lookup"]
    inputs: list[SignalName] = Field(min_length=1, max_length=2, description="1 or 2 signals")
    breakpoints: list[list[Number]] = Field(description="one increasing list per input")
    values: list[Number] | list[list[Number]] = Field(
        description="the table: a list (1 input) or rows per breakpoint of the first input"
    )

    def signal_inputs(self):
        return list(self.inputs)


class GainScheduleBlock(_Block):
    """y = K(s) · u: a gain looked up in 1 or 2 scheduling signals s (e.g. V, qdyn)."""

    type: Literal["gain_schedule"]
    input: SignalName
    schedule: list[SignalName] = Field(min_length=1, max_length=2, description="1 or 2 signals")
    breakpoints: list[list[Number]] = Field(description="one increasing list per signal")
    gains: list[Number] | list[list[Number]] = Field(description="the gain table")

    def signal_inputs(self):
        return [self.input, *self.schedule]


class TransportDelayBlock(_Block):
    """y(t) = u(t - delay): a Padé approximation (continuous) or whole samples (discrete)."""

    type: Literal["transport_delay"]
    input: SignalName
    delay: Positive = Field(description="the delay [s]")
    pade_order: Annotated[int, Field(strict=True, ge=1, le=8)] = Field(
        2, description="order of the Padé approximation (continuous controllers)"
    )


class SampleHoldBlock(_Block):
    """y = u sampled every period and held (zero-order hold)."""

    type: Literal["sample_hold"]
    input: SignalName
    period: Positive = Field(description="the sample period [s], a whole number of steps")
    feedthrough: ClassVar[bool] = False


class QuantizerBlock(_WithScalar):
    """y = resolution · round(u / resolution)."""

    type: Literal["quantizer"]
    SCALAR: ClassVar[tuple[str, str, str]] = ("resolution", "resolution_deg", "the quantizer")
    input: SignalName
    resolution: Positive | None = Field(None, description="the quantum")
    resolution_deg: Positive | None = Field(None, description="the quantum [deg]")


class NoiseBlock(_WithScalar):
    """y = u + σ n: band-limited white noise n, a new sample every sample_time (held)."""

    type: Literal["noise"]
    SCALAR: ClassVar[tuple[str, str, str]] = (
        "standard_deviation",
        "standard_deviation_deg",
        "the noise",
    )
    input: SignalName
    standard_deviation: NonNegative | None = Field(None, description="σ of the noise")
    standard_deviation_deg: NonNegative | None = Field(None, description="σ [deg]")
    sample_time: Positive | None = Field(None, description="[s] (default: the step)")


BLOCK_MODELS = (
    GainBlock, SumBlock, ProductBlock, PolynomialBlock, FunctionBlock, IntegratorBlock, PIDBlock,
    TransferFunctionBlock, StateSpaceBlock, LeadLagBlock, WashoutBlock, FirstOrderBlock,
    SecondOrderBlock, SaturationBlock, RateLimitBlock, DeadZoneBlock, SwitchBlock, LookupBlock,
    GainScheduleBlock, TransportDelayBlock, SampleHoldBlock, QuantizerBlock, NoiseBlock,
)  # fmt: skip
#: every accepted block `type` (aliases included)
BLOCK_TYPES = tuple(
    name for model in BLOCK_MODELS for name in model.model_fields["type"].annotation.__args__
)
Block = Annotated[Union[BLOCK_MODELS], Field(discriminator="type")]  # noqa: UP007
