"""Pass/fail checks of a scenario, evaluated on its results (`checks:` in a scenario file).

    checks:
      - {name: pitch stays small, type: max_abs, signal: theta_deg, limit: 10, window: [0, 20]}
      - {name: airspeed recovers, type: final, signal: V, min: 44, max: 46}
      - {name: altitude settles, type: settles, signal: H, value: 609.6, tolerance: 5, by: 100}
      - {name: small overshoot, type: overshoot, signal: theta_deg, max_percent: 20}
      - {name: glideslope received, type: never, signal: gs_flag}
      - {name: no guard stop, type: stop_reason, forbidden: ["model validity"]}
      - {name: altitude band, type: bounds, signal: H, min: 500, max: 700}

Signals are named as for `Results` lookup ('V', 'states/V', 'navigation/ils1/gs_flag'); a name
ending in `_deg` is an angle signal in degrees (`theta_deg` is theta, rad -> deg; `q_deg` is q in
deg/s), and the limits of the check are then in degrees. NaN samples (members that stopped
early) are left out. For an ensemble, each member is checked and the check passes when every
member passes; the reported value is that of the worst member.

    outcomes = evaluate_checks(scenario.checks, results)    # list[CheckOutcome]
"""

from __future__ import annotations

import json
import math
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, Field, model_validator

from ..fields import Name, NonNegative, Number, Strict

Window = tuple[Number, Number]
ANGLE_UNITS = {"rad": "deg", "rad/s": "deg/s", "rad/s^2": "deg/s^2"}


class _Check(Strict):
    name: Name = Field(description="name of the check (reported, JUnit test case); printable")
    description: str = Field("", description="what the check asserts (free text)")


class _SignalCheck(_Check):
    signal: str = Field(
        min_length=1,
        description="signal name as in the results ('V', 'states/V', 'navigation/ils1/gs_flag'); "
        "a name ending in _deg is an angle in degrees (limits in degrees)",
    )
    window: Window | None = Field(
        None, description="[start, end] time window [s] (default: the whole run)"
    )

    @model_validator(mode="after")
    def _check_window(self):
        if self.window is not None and self.window[0] > self.window[1]:
            raise ValueError("window: the start must not be after the end")
        return self


class MaxAbsCheck(_SignalCheck):
    """The largest |signal| in the window is at most `limit`."""

    type: Literal["max_abs"] = Field(description="check type")
    limit: NonNegative = Field(description="largest allowed |signal|")


class BoundsCheck(_SignalCheck):
    """The signal stays within [min, max] throughout the window."""

    type: Literal["bounds"] = Field(description="check type")
    min: Number | None = Field(None, description="lowest allowed value")
    max: Number | None = Field(None, description="highest allowed value")

    @model_validator(mode="after")
    def _check_bounds(self):
        _bounds(self)
        return self


class FinalCheck(_SignalCheck):
    """The last value (the last finite sample in the window) lies within [min, max]."""

    type: Literal["final"] = Field(description="check type")
    min: Number | None = Field(None, description="lowest allowed final value")
    max: Number | None = Field(None, description="highest allowed final value")

    @model_validator(mode="after")
    def _check_bounds(self):
        _bounds(self)
        return self


class SettlesCheck(_SignalCheck):
    """From time `by` to the end (of the window), |signal - value| ≤ tolerance."""

    type: Literal["settles"] = Field(description="check type")
    value: Number | None = Field(
        None, description="value to settle to (default: the final value of the signal)"
    )
    tolerance: NonNegative = Field(description="allowed distance from the value")
    by: Number = Field(description="time by which the signal has settled [s]")


class OvershootCheck(_SignalCheck):
    """Overshoot of a step-like response: the excursion beyond the target in the direction of
    the change, as a percentage of |target - initial|, is at most `max_percent`."""

    type: Literal["overshoot"] = Field(description="check type")
    max_percent: NonNegative = Field(description="largest allowed overshoot [%]")
    target: Number | None = Field(
        None, description="the commanded (final) value (default: the final value of the signal)"
    )
    initial: Number | None = Field(
        None, description="the value before the change (default: the first value in the window)"
    )


class NeverCheck(_SignalCheck):
    """A flag (a signal that is true when non-zero) is never raised in the window."""

    type: Literal["never"] = Field(description="check type: the flag is never raised")


class AlwaysCheck(_SignalCheck):
    """A flag is raised (non-zero) at every sample of the window."""

    type: Literal["always"] = Field(description="check type: the flag is always raised")


class StopReasonCheck(_Check):
    """How the run ended: `expected` and `forbidden` are texts matched within the stop reason
    ('completed', 'stop condition', 'model validity', 'airspeed V below', ...)."""

    type: Literal["stop_reason"] = Field(description="check type")
    expected: str | None = Field(
        None, description="text the stop reason must contain (e.g. 'completed')"
    )
    forbidden: list[str] = Field(
        default_factory=list, description="texts the stop reason must not contain"
    )

    @model_validator(mode="after")
    def _check_given(self):
        if self.expected is None and not self.forbidden:
            raise ValueError("give expected or forbidden (or both)")
        return self


Check = Annotated[
    MaxAbsCheck
    | BoundsCheck
    | FinalCheck
    | SettlesCheck
    | OvershootCheck
    | NeverCheck
    | AlwaysCheck
    | StopReasonCheck,
    Field(discriminator="type"),
]
CHECK_TYPES = ("max_abs", "bounds", "final", "settles", "overshoot", "never", "always",
               "stop_reason")  # fmt: skip


def _bounds(check) -> None:
    if check.min is None and check.max is None:
        raise ValueError("give min or max (or both)")
    if check.min is not None and check.max is not None and check.min > check.max:
        raise ValueError("min must not exceed max")


# --- evaluation ------------------------------------------------------------------------------


class CheckOutcome(BaseModel):
    """The result of one check on one run (or the worst member of an ensemble)."""

    name: str
    type: str
    passed: bool
    value: float | str | None = None  # the measured value (None when there was none)
    limit: str = ""  # the limit, as text ("<= 10", "[44, 46]")
    message: str = ""  # one line: what was measured against what
    member: int | None = None  # ensembles: the member reported (the worst)
    failed_members: int | None = None  # ensembles: how many members failed
    error: bool = False  # the check could not be evaluated (e.g. unknown signal)

    def line(self) -> str:
        return f"{'PASS' if self.passed else 'FAIL'}  {self.name}: {self.message}"


def _fmt(value: float) -> str:
    return f"{value:.6g}"


def _signal(results, name: str) -> tuple[np.ndarray, str]:
    """(values, units) of a signal; a `_deg` name converts an angle signal to degrees."""
    try:
        return np.asarray(results[name], dtype=float), results.units_of(name)
    except KeyError as first:
        if name.endswith("_deg"):
            base = name[: -len("_deg")]
            try:
                units = results.units_of(base)
            except KeyError:
                raise first from None
            if units not in ANGLE_UNITS:
                raise KeyError(
                    f"{base!r} is not an angle signal (units {units or 'none'!r}); "
                    f"drop the _deg suffix"
                ) from None
            return np.degrees(np.asarray(results[base], dtype=float)), ANGLE_UNITS[units]
        raise


def missing_signal(results, name: str) -> str | None:
    """Why `name` (a signal, or an angle's `_deg` name) cannot be looked up in `results`,
    or None when it can (e.g. before a run, on a results skeleton)."""
    try:
        _signal(results, name)
    except KeyError as exc:
        return str(exc.args[0]) if exc.args else str(exc)
    return None


def _window(results, check) -> tuple[np.ndarray, np.ndarray, str]:
    """(time, values, units) of the check's signal in its window, finite samples only."""
    values, units = _signal(results, check.signal)
    t = np.asarray(results.time, dtype=float)
    keep = np.isfinite(values)
    if check.window is not None:
        keep &= (t >= check.window[0] - 1e-9) & (t <= check.window[1] + 1e-9)
    return t[keep], values[keep], units


def _where(check) -> str:
    return (
        ""
        if check.window is None
        else f" over [{_fmt(check.window[0])}, {_fmt(check.window[1])}] s"
    )


def _range_text(low, high) -> str:
    if low is None:
        return f"<= {_fmt(high)}"
    if high is None:
        return f">= {_fmt(low)}"
    return f"[{_fmt(low)}, {_fmt(high)}]"


def _inside(value, low, high) -> bool:
    return (low is None or value >= low) and (high is None or value <= high)


def evaluate_check(check, results) -> CheckOutcome:
    """Evaluate one check on a single run (Results with members None)."""
    base = {"name": check.name, "type": check.type}
    if check.type == "stop_reason":
        return _stop_reason(check, results, base)
    try:
        t, y, units = _window(results, check)
    except KeyError as exc:
        message = str(exc.args[0]) if exc.args else str(exc)
        return CheckOutcome(**base, passed=False, error=True, message=message)
    if len(y) == 0:
        return CheckOutcome(
            **base, passed=False, error=True, message=f"no samples of {check.signal}{_where(check)}"
        )
    u = f" {units}" if units and units != "1" else ""
    return _SIGNAL_CHECKS[check.type](check, t, y, u, base)


def _stop_reason(check, results, base: dict) -> CheckOutcome:
    reason = str(results.metadata.get("stop_reason", ""))
    problems = []
    if check.expected is not None and check.expected not in reason:
        problems.append(f"expected {check.expected!r}")
    problems += [f"forbidden {text!r}" for text in check.forbidden if text in reason]
    limit = "; ".join(
        ([f"contains {check.expected!r}"] if check.expected is not None else [])
        + [f"not {text!r}" for text in check.forbidden]
    )
    message = f"stop reason {reason!r}" + (f" ({', '.join(problems)})" if problems else "")
    return CheckOutcome(**base, passed=not problems, value=reason, limit=limit, message=message)


# Each evaluator of a signal check takes (check, t, y, u, base): the finite samples of the
# window (t [s], y in the signal's units), " units" for messages and the outcome's name/type.


def _max_abs(check, t, y, u, base) -> CheckOutcome:
    k = int(np.argmax(np.abs(y)))
    value = float(abs(y[k]))
    passed = value <= check.limit
    relation = "<=" if passed else "exceeds"
    message = (
        f"max |{check.signal}| = {_fmt(value)}{u} at t = {_fmt(t[k])} s{_where(check)} "
        f"{relation} the limit {_fmt(check.limit)}{u}"
    )
    return CheckOutcome(**base, passed=passed, value=value, limit=f"<= {_fmt(check.limit)}",
                        message=message)  # fmt: skip


def _within_bounds(check, t, y, u, base) -> CheckOutcome:
    label = check.signal
    low, high = float(np.min(y)), float(np.max(y))
    limit = _range_text(check.min, check.max)
    below = check.min is not None and low < check.min
    above = check.max is not None and high > check.max
    if below or above:
        k = int(np.argmin(y) if below else np.argmax(y))
        value = float(y[k])
        message = (
            f"{label} = {_fmt(value)}{u} at t = {_fmt(t[k])} s is outside {limit}{u}{_where(check)}"
        )
        return CheckOutcome(**base, passed=False, value=value, limit=limit, message=message)
    margins = []
    if check.min is not None:
        margins.append((low - check.min, low))
    if check.max is not None:
        margins.append((check.max - high, high))
    value = min(margins)[1]  # the extreme closest to its limit
    message = f"{label} within [{_fmt(low)}, {_fmt(high)}]{u}{_where(check)}, inside {limit}"
    return CheckOutcome(**base, passed=True, value=float(value), limit=limit, message=message)


def _final(check, t, y, u, base) -> CheckOutcome:
    value = float(y[-1])
    limit = _range_text(check.min, check.max)
    passed = _inside(value, check.min, check.max)
    message = (
        f"final {check.signal} = {_fmt(value)}{u} at t = {_fmt(t[-1])} s "
        f"{'inside' if passed else 'outside'} {limit}{u}"
    )
    return CheckOutcome(**base, passed=passed, value=value, limit=limit, message=message)


def _settles(check, t, y, u, base) -> CheckOutcome:
    label = check.signal
    target = float(y[-1]) if check.value is None else check.value
    late = t >= check.by - 1e-9
    if not late.any():
        message = f"no samples of {label} after t = {_fmt(check.by)} s"
        return CheckOutcome(**base, passed=False, error=True, message=message)
    error = np.abs(y[late] - target)
    k = int(np.argmax(error))
    value = float(error[k])
    passed = value <= check.tolerance
    limit = f"|{label} - {_fmt(target)}| <= {_fmt(check.tolerance)} from t = {_fmt(check.by)} s"
    if passed:
        message = (
            f"within {_fmt(value)}{u} of {_fmt(target)}{u} from t = {_fmt(check.by)} s "
            f"(tolerance {_fmt(check.tolerance)}{u})"
        )
    else:
        message = (
            f"|{label} - {_fmt(target)}| = {_fmt(value)}{u} at t = {_fmt(t[late][k])} s, "
            f"after t = {_fmt(check.by)} s: exceeds the tolerance {_fmt(check.tolerance)}{u}"
        )
    return CheckOutcome(**base, passed=passed, value=value, limit=limit, message=message)


def _overshoot(check, t, y, u, base) -> CheckOutcome:
    label = check.signal
    target = float(y[-1]) if check.target is None else check.target
    initial = float(y[0]) if check.initial is None else check.initial
    change = target - initial
    if change == 0:
        return CheckOutcome(**base, passed=False, error=True,
                            message=f"{label}: the target equals the initial value "
                            f"({_fmt(target)}), no step to overshoot")  # fmt: skip
    beyond = (y - target) * math.copysign(1.0, change)
    k = int(np.argmax(beyond))
    percent = max(0.0, float(beyond[k])) / abs(change) * 100.0
    passed = percent <= check.max_percent
    message = (
        f"overshoot of {label} {_fmt(percent)} % (peak {_fmt(y[k])}{u} at t = {_fmt(t[k])} s, "
        f"step {_fmt(initial)} -> {_fmt(target)}{u}) "
        f"{'<=' if passed else 'exceeds'} {_fmt(check.max_percent)} %"
    )
    return CheckOutcome(**base, passed=passed, value=percent,
                        limit=f"<= {_fmt(check.max_percent)} %", message=message)  # fmt: skip


def _flag(check, t, y, u, base) -> CheckOutcome:
    """never: a flag (true when non-zero) is never raised; always: it is raised throughout."""
    label = check.signal
    raised = y != 0
    wrong = raised if check.type == "never" else ~raised
    count = int(wrong.sum())
    passed = count == 0
    state = "raised" if check.type == "never" else "not raised"
    message = (
        f"{label} {check.type} raised{_where(check)}"
        if passed
        else f"{label} {state} at t = {_fmt(t[np.argmax(wrong)])} s ({count} samples)"
        f"{_where(check)}"
    )
    return CheckOutcome(**base, passed=passed, value=float(count), limit=f"{check.type} raised",
                        message=message)  # fmt: skip


#: check type -> evaluator of the signal checks (every type of CHECK_TYPES but stop_reason)
_SIGNAL_CHECKS = {
    "max_abs": _max_abs,
    "bounds": _within_bounds,
    "final": _final,
    "settles": _settles,
    "overshoot": _overshoot,
    "never": _flag,
    "always": _flag,
}


def evaluate_checks(checks, results) -> list[CheckOutcome]:
    """Evaluate every check; for an ensemble, per member (the worst member is reported)."""
    if results.members is None:
        return [evaluate_check(check, results) for check in checks]
    members = [results.member(i) for i in range(results.members)]
    outcomes = []
    for check in checks:
        per_member = [evaluate_check(check, m) for m in members]
        failed = [i for i, o in enumerate(per_member) if not o.passed]
        if failed:
            worst = _worst(check, per_member, failed)
        else:
            worst = _worst(check, per_member, range(len(per_member)))
        outcome = per_member[worst].model_copy(
            update={"member": worst, "failed_members": len(failed)}
        )
        if len(per_member) > 1:
            note = (
                f"{len(failed)} of {len(per_member)} members failed; member {worst}: "
                if failed
                else f"all {len(per_member)} members passed; worst, member {worst}: "
            )
            outcome.message = note + outcome.message
        outcomes.append(outcome)
    return outcomes


def _worst(check, outcomes, candidates) -> int:
    """The member to report: errors first, then the largest measured value (for a lower
    bound or a final value inside bounds, the first failing member)."""
    candidates = list(candidates)
    errors = [i for i in candidates if outcomes[i].error]
    if errors:
        return errors[0]
    if check.type in ("max_abs", "settles", "overshoot", "never", "always"):
        return max(candidates, key=lambda i: float(outcomes[i].value or 0.0))
    return candidates[0]


def outcomes_json(outcomes: list[CheckOutcome]) -> str:
    """JSON text of the outcomes (stored in results metadata under 'checks')."""
    return json.dumps([o.model_dump() for o in outcomes])


def outcomes_from_json(text: str) -> list[CheckOutcome]:
    return [CheckOutcome.model_validate(item) for item in json.loads(text or "[]")]


def format_outcomes(outcomes: list[CheckOutcome]) -> str:
    """The check report printed by `fdc sim` (one line per check)."""
    failed = sum(not o.passed for o in outcomes)
    head = f"Checks: {len(outcomes) - failed} passed, {failed} failed"
    return "\n".join([head, *(f"  {o.line()}" for o in outcomes)])
