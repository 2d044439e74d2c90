"""The scenario: what to simulate. A validated pydantic model, independent of any file.

Scenario files (YAML or TOML, fdc_cli.formats.scenario_file) are this model written out; every
field below is documented in the JSON Schema printed by `fdc schema` and in
docs/scenario-file.md. SI units and radians, except where a field name says otherwise.
"""

from __future__ import annotations

import copy
import math
from typing import Annotated, Literal

from pydantic import Field, model_validator

from ..analysis.trim_request import TrimRequest
from ..autopilot.schema import AutopilotSection, check_navaids
from ..control.graph import navigation_problems
from ..control.schema import ControlSection
from ..fields import FieldProblems, NonNegative, Number, Positive, Strict, one_of
from ..model.constants import TROPOPAUSE
from ..model.signals import ANY_INPUT_NAMES, ANY_STATE_NAMES
from ..navigation.navaids import NavaidsSection
from .checks import Check
from .disturbances import TurbulenceSection, WindSection
from .layout import RECORDED
from .pilot_inputs import InputsSection

#: the inline trim of a scenario (`initial.trim`) is a trim request as `fdc trim` takes it
TrimSpec = TrimRequest


class InitialSection(Strict):
    """The initial condition: an inline trim, a trim file, or an explicit state and inputs."""

    trim: TrimSpec | None = Field(None, description="trim this condition first")
    trim_file: str | None = Field(
        None,
        description="a trim file written by `fdc trim -o` (or an FDC .tri file), "
        "relative to the scenario file",
    )
    state: dict[str, Number] | None = Field(
        None,
        description="explicit state by canonical name (SI, rad); missing names are 0, "
        "V defaults to the aircraft's nominal airspeed (Beaver: 45 m/s)",
    )
    inputs: dict[str, Number] | None = Field(
        None,
        description="explicit inputs by canonical name (rad, rpm, inHg) with state; "
        "defaults: the aircraft's nominal inputs (Beaver: n = 1800, pz = 20, others 0)",
    )

    @model_validator(mode="after")
    def _check(self):
        kind = one_of(self, ("trim", "trim_file", "state"), "the initial condition")
        if self.inputs is not None and kind != "state":
            raise ValueError("inputs go with an explicit state")
        for names, given, what in (
            (ANY_STATE_NAMES, self.state, "state"),
            (ANY_INPUT_NAMES, self.inputs, "inputs"),
        ):
            unknown = sorted(set(given or {}) - set(names))
            if unknown:
                raise ValueError(f"unknown {what} names {unknown} (allowed: {', '.join(names)})")
        if (self.state or {}).get("V", math.inf) <= 0:  # unset: the nominal airspeed, > 0
            raise ValueError("the initial airspeed V must be positive")
        return self


#: the shortest integration step [s]: finer steps only accumulate round-off
MIN_STEP = 1e-6
#: the longest simulated time [s] (a year); longer runs are refused before any work
MAX_DURATION = 365 * 86400.0
#: the final time is kept on the recording grid by searching this many intervals at most
_GRID_SEARCH = 10_000


class TimeSection(Strict):
    duration: Positive = Field(
        description=f"simulated time [s], at most {MAX_DURATION:g} s (a year)"
    )
    step: Positive = Field(
        0.01,
        description=f"integration step [s] (fixed-step integrators), at least {MIN_STEP:g} s",
    )
    output_interval: Positive | None = Field(
        None,
        description="recording interval [s], a whole multiple of step (default: "
        "the step, or 0.1 s when that is a whole multiple)",
    )

    @model_validator(mode="after")
    def _check(self):
        problems = []
        if self.duration > MAX_DURATION:
            problems.append((("duration",), f"{self.duration:g} s is too long (allowed: up to "
                             f"{MAX_DURATION:g} s, a year)"))  # fmt: skip
        if self.step < MIN_STEP:
            problems.append((("step",), f"{self.step:g} s is too small (allowed: {MIN_STEP:g} "
                             "s up to the duration)"))  # fmt: skip
        elif self.step > self.duration:
            problems.append((("step",), "the step must not exceed the duration"))
        elif not _whole_multiple(self.duration, self.step):
            problems.append((("duration",), f"{self.duration:g} s is not a whole number of "
                             f"steps of {self.step:g} s"))  # fmt: skip
        elif self.output_interval is not None and not (
            _whole_multiple(self.output_interval, self.step)
            and self.output_interval <= self.duration
        ):
            problems.append((("output_interval",), f"{self.output_interval:g} s must be a "
                             f"whole multiple of the step {self.step:g} s and not longer than "
                             "the duration"))  # fmt: skip
        if problems:
            raise FieldProblems(problems)
        return self

    @property
    def steps(self) -> int:
        return round(self.duration / self.step)

    @property
    def record_every(self) -> int:
        """Steps between recorded samples: the largest divisor of the step count up to the
        requested interval, so that the final time is on the recording grid (searched over
        at most _GRID_SEARCH candidates, else their greatest common divisor)."""
        interval = self.output_interval
        if interval is None:
            interval = (
                0.1 if _whole_multiple(0.1, self.step) and self.duration >= 0.1 else self.step
            )
        steps = self.steps
        every = max(1, min(round(interval / self.step), steps))
        for candidate in range(every, max(0, every - _GRID_SEARCH), -1):
            if steps % candidate == 0:
                return candidate
        return math.gcd(steps, every)


def _whole_multiple(value: float, unit: float) -> bool:
    n = round(value / unit)
    return n >= 1 and abs(n * unit - value) <= 1e-9 * max(value, 1.0)


FIXED_STEP = ("rk4", "euler", "ab2", "ab3")
ADAPTIVE = ("rk45", "dop853", "lsoda")


class IntegratorSection(Strict):
    method: Literal["rk4", "euler", "ab2", "ab3", "rk45", "dop853", "lsoda"] = Field(
        "rk4",
        description="rk4 (default), euler, ab2/ab3 (Adams-Bashforth; fixed step), or "
        "scipy's adaptive rk45, dop853, lsoda",
    )
    rtol: Positive = Field(1e-8, description="relative tolerance (adaptive methods)")
    atol: Positive = Field(1e-10, description="absolute tolerance (adaptive methods)")


class StopSection(Strict):
    """Conditions that end a run early; each is recorded as the stop reason."""

    altitude_below: Number | None = Field(None, description="stop when H falls below [m]")
    altitude_above: Number | None = Field(None, description="stop when H rises above [m]")
    airspeed_outside: tuple[Number, Number] | None = Field(
        None, description="stop when V leaves [low, high] [m/s]"
    )
    theta_abs_above_deg: Positive | None = Field(
        None, description="stop when |theta| exceeds [deg]"
    )
    phi_abs_above_deg: Positive | None = Field(None, description="stop when |phi| exceeds [deg]")
    ground: Number | None = Field(
        0.0,
        description="altitude of the ground [m]: a run that falls below it stops there (model "
        "validity: there is no ground-contact model; exit 4, results marked incomplete); "
        "null for no ground stop",
    )

    @model_validator(mode="after")
    def _check(self):
        if self.airspeed_outside and self.airspeed_outside[0] >= self.airspeed_outside[1]:
            raise ValueError("airspeed_outside: the lower limit must be below the upper limit")
        return self


def check_initial_altitude(altitude: float, ground: float | None) -> str | None:
    """What is wrong with an initial altitude H [m] (None when nothing): below the ground, or
    outside the atmosphere model (0 to 11 000 m, the troposphere)."""
    if ground is not None and altitude < ground:
        return f"the initial altitude {altitude:g} m is below the ground (stop.ground {ground:g} m)"
    if not 0.0 <= altitude <= TROPOPAUSE:
        return (
            f"the initial altitude {altitude:g} m is outside the atmosphere model "
            f"(0 to {TROPOPAUSE:g} m)"
        )
    return None


RECORD_GROUPS = tuple(RECORDED)  # the groups of the signal vector, in file order
RECORDABLE = (*RECORD_GROUPS, "control", "navigation")


class Distribution(Strict):
    """Per-member values of one scenario field: a list, or a random distribution."""

    path: str = Field(
        description="scenario field, as for --set (e.g. initial.trim.speed, "
        "inputs.deltae[0].amplitude_deg)"
    )
    values: list[Number] | None = Field(None, description="one value per member")
    normal: tuple[Number, NonNegative] | None = Field(
        None, description="[mean, standard deviation]"
    )
    uniform: tuple[Number, Number] | None = Field(None, description="[low, high]")

    @model_validator(mode="after")
    def _check(self):
        one_of(self, ("values", "normal", "uniform"), f"the variation of {self.path}", True)
        if self.uniform and self.uniform[0] > self.uniform[1]:
            raise ValueError("uniform: low must not exceed high")
        return self


class EnsembleSection(Strict):
    members: Annotated[int, Field(strict=True, ge=1, le=1_000_000)] = Field(
        description="number of members run together"
    )
    vary: list[Distribution] = Field(default_factory=list, description="per-member variations")

    @model_validator(mode="after")
    def _check(self):
        for item in self.vary:
            if item.values is not None and len(item.values) != self.members:
                raise ValueError(
                    f"vary {item.path}: {len(item.values)} values for {self.members} members"
                )
        return self


class Scenario(Strict):
    """A simulation scenario."""

    description: str = Field("", description="what the scenario shows")
    aircraft: str = Field(
        "beaver", description="aircraft data file (relative to the scenario file) or a bundled name"
    )
    initial: InitialSection = Field(
        default_factory=lambda: InitialSection(trim=TrimSpec()),
        description="initial condition (default: level trim at the aircraft's nominal "
        "airspeed, H = 0)",
    )
    time: TimeSection
    integrator: IntegratorSection = Field(default_factory=IntegratorSection)
    model: Literal["nonlinear", "linear"] = Field(
        "nonlinear", description="nonlinear model, or the linear model about the initial trim"
    )
    inputs: InputsSection = Field(
        default_factory=InputsSection, description="pilot inputs added to the trim values"
    )
    wind: WindSection = Field(default_factory=WindSection, description="deterministic wind")
    turbulence: TurbulenceSection | None = Field(None, description="atmospheric turbulence")
    navaids: NavaidsSection = Field(
        default_factory=lambda: NavaidsSection({}),
        description="radio navigation aids by name (ILS, VOR, DME, VOR/DME); recorded under "
        "navigation/<name>",
    )
    stop: StopSection = Field(default_factory=StopSection)
    autopilot: AutopilotSection | None = Field(
        None,
        description="the Beaver autopilot flying the aircraft closed loop (docs/autopilot.md): "
        "modes, references, events and hardware options; its deflections add to the trim and "
        "pilot inputs; fixed-step integrators only",
    )
    control: ControlSection | None = Field(
        None,
        description="your own flight-control laws (docs/control-laws.md): references, blocks "
        "wired by signal names, outputs added to the aircraft's inputs, actuators; recorded "
        "under control/<name>; fixed-step integrators only",
    )
    record: list[
        Literal[RECORDABLE]  # the names of simulation/layout.RECORDED, and navigation
    ] = Field(
        default_factory=lambda: list(RECORDABLE),
        description="signal groups to record (turbulence, autopilot and navigation only when "
        "the scenario has them; navigation needs the states)",
    )  # fmt: skip
    seed: Annotated[int, Field(strict=True, ge=0)] = Field(0, description="random seed")
    ensemble: EnsembleSection | None = Field(None, description="run N members at once")
    checks: list[Check] = Field(
        default_factory=list,
        description="pass/fail criteria evaluated on the results (`fdc sim` exits 5 when one "
        "fails); see docs/batch-and-campaigns.md",
    )

    @model_validator(mode="after")
    def _check(self):
        sample = self.turbulence.noise_sample_time if self.turbulence else None
        if sample is not None and not _whole_multiple(sample, self.time.step):
            raise ValueError(
                f"turbulence.noise_sample_time {sample:g} s must be a whole multiple of the "
                f"step {self.time.step:g} s"
            )
        if self.autopilot is not None:
            self._check_autopilot()
        if self.control is not None:
            self._check_control()
        if self.ensemble is not None and self.ensemble.vary:
            self._check_vary()
        if self.initial.state is not None:
            wrong = check_initial_altitude(self.initial.state.get("H", 0.0), self.stop.ground)
            if wrong:
                raise FieldProblems([(("initial", "state", "H"), wrong)])
        return self

    def _check_vary(self) -> None:
        """Every varied path names a number field of the scenario, and a member with a
        typical value (the first value, the mean, the low end) is a valid scenario."""
        from .overrides import set_path

        base = self.model_dump(exclude_none=True, exclude={"ensemble"})
        problems = []
        for k, item in enumerate(self.ensemble.vary):
            value = item.values[0] if item.values else (item.normal or item.uniform)[0]
            data = copy.deepcopy(base)
            try:
                set_path(data, item.path, float(value))
            except ValueError as exc:
                problems.append((("ensemble", "vary", k, "path"), str(exc)))
                continue
            why = invalid_member(data)
            if why:
                problems.append((("ensemble", "vary", k, "path"),
                                 f"a member with {item.path} = {value:g} {why}"))  # fmt: skip
        if problems:
            raise FieldProblems(problems)

    def _fixed_step_only(self, section: str, why: str) -> None:
        if self.integrator.method in ADAPTIVE:
            raise ValueError(
                f"{section}: needs a fixed-step integrator ({', '.join(FIXED_STEP)}); {why} "
                f"(got {self.integrator.method})"
            )

    def _whole_samples(self, field: str, rate_hz: float) -> None:
        sample = 1.0 / rate_hz
        if not _whole_multiple(sample, self.time.step):
            raise ValueError(
                f"{field}: the sample time 1/{rate_hz:g} Hz = {sample:g} s must be a whole "
                f"multiple of the step {self.time.step:g} s"
            )

    def _check_control(self) -> None:
        section = self.control
        self._fixed_step_only("control", "sampled blocks run at the step boundaries")
        if section.sample_rate_hz is not None:
            self._whole_samples("control.sample_rate_hz", section.sample_rate_hz)
        if self.autopilot is not None:
            both = sorted(set(section.outputs) & {"deltae", "deltaa", "deltar"})
            if both:
                raise ValueError(
                    f"control.outputs: the autopilot drives {', '.join(both)} already; "
                    "give each input one controller"
                )
        kinds = self.navaids.types()
        problems = navigation_problems(section, kinds)
        if problems:
            raise FieldProblems([(("control", *loc), message) for loc, message in problems])
        for name, block in section.blocks.items():
            for field in ("period", "sample_time"):
                value = getattr(block, field, None)
                if value is not None and not _whole_multiple(value, self.time.step):
                    raise ValueError(
                        f"control.blocks.{name}.{field}: {value:g} s must be a whole multiple "
                        f"of the step {self.time.step:g} s"
                    )

    def _check_autopilot(self) -> None:
        section = self.autopilot
        self._fixed_step_only("autopilot", "the autopilot's discrete logic runs once per step")
        kinds = self.navaids.types()
        try:
            check_navaids(section, kinds)
        except ValueError as exc:
            raise ValueError(f"autopilot: {exc}") from None
        if section.fcc.type == "discrete":
            self._whole_samples("autopilot.fcc", section.fcc.sample_rate)


def invalid_member(data: dict) -> str:
    """'' when `data` (an ensemble member's scenario fields) is a valid Scenario, else why
    not, in one line ("is not a valid scenario: initial.trim.speed: ...")."""
    from pydantic import ValidationError

    try:
        Scenario.model_validate(data)
    except ValidationError as exc:
        found = [
            f"{'.'.join(str(p) for p in error['loc'])}: {error['msg']}"
            for error in exc.errors(include_url=False)[:3]
        ]
        return "is not a valid scenario: " + "; ".join(found)
    return ""
