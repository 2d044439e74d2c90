"""The tasks of the gymnasium environment (stepping/environment.py): their settings, the
signals they add to the observations and their rewards. numpy only (no gymnasium).

Every task draws its references per member at a reset (a number, or a [low, high] range drawn
uniformly from the environment's random generator) and gives, each environment step,

    reward = −Σ (error_i / scale_i)²      (a dimensionless number ≤ 0, 0 on the reference)

- attitude: θ − θref and φ − φref, θref = θ0 + pitch_deg, φref = roll_deg, scale scale_deg;
- altitude: H − Href (Href = H0 + altitude_change, scale altitude_scale) and V − V0 (scale
  speed_scale), θ0, H0, V0 the member's initial values;
- ils: the geometric localiser and glideslope deviation angles Γ_loc, ε_gs of an ILS of the
  scenario's navaids, each over its full-scale deflection (150 µA over the sensitivity:
  150 / (1.4·x_loc) and 150·|γgs| / 625 rad), i.e. the deviations in full-scale "dots".
"""

from __future__ import annotations

from typing import Annotated, ClassVar, Literal

import numpy as np
from pydantic import Field, TypeAdapter, ValidationError

from ..errors import UsageError
from ..fields import Number, Positive, Strict
from ..units import DEG
from .names import Signals

Reference = Number | tuple[Number, Number]


class AttitudeTask(Strict):
    """Pitch and roll attitude tracking."""

    type: Literal["attitude"]
    pitch_deg: Reference = Field(0.0, description="θref − θ0 [deg], or a range drawn per member")
    roll_deg: Reference = Field(0.0, description="φref [deg], or a range drawn per member")
    scale_deg: Positive = Field(5.0, description="the error counted as 1 in the reward [deg]")


class AltitudeTask(Strict):
    """Altitude hold (at the initial airspeed)."""

    type: Literal["altitude"]
    altitude_change: Reference = Field(0.0, description="Href − H0 [m], or a range per member")
    altitude_scale: Positive = Field(10.0, description="the H error counted as 1 [m]")
    speed_scale: Positive = Field(5.0, description="the V error counted as 1 [m/s]")


class ILSTask(Strict):
    """An ILS approach: localiser and glideslope tracking."""

    type: Literal["ils"]
    navaid: str | None = Field(None, description="the ILS of navaids (default: the only one)")


TaskSpec = Annotated[AttitudeTask | AltitudeTask | ILSTask, Field(discriminator="type")]
TASK_TYPES = ("attitude", "altitude", "ils")
#: in a task class's default actions: the aircraft's engine control, which a task at work
#: names by the first of POWER_INPUTS its aircraft has (the Beaver's engine speed, a jet's
#: throttle)
POWER = "power"
POWER_INPUTS = ("n", "throttle")
_SPEC = TypeAdapter(TaskSpec)


def task_spec(task) -> AttitudeTask | AltitudeTask | ILSTask:
    """The validated task: a name ("attitude", "altitude", "ils") or a mapping with its type
    and settings. UsageError with one line per problem."""
    if isinstance(task, (AttitudeTask, AltitudeTask, ILSTask)):
        return task
    if isinstance(task, str):
        task = {"type": task}
    if not isinstance(task, dict) or task.get("type") not in TASK_TYPES:
        raise UsageError(f"task: one of {', '.join(TASK_TYPES)} (or a mapping with its type)")
    try:
        return _SPEC.validate_python(task)
    except ValidationError as error:
        lines = [
            f"task.{'.'.join(str(p) for p in e['loc'][1:])}: {e['msg']}" for e in error.errors()
        ]
        raise UsageError("\n".join(dict.fromkeys(lines))) from None


def _draw(reference, rng: np.random.Generator, members: int) -> np.ndarray:
    if isinstance(reference, tuple):
        low, high = reference
        return rng.uniform(low, high, members)
    return np.full(members, float(reference))


class Task:
    """A task at work: its added signals (name -> (units, description)), default observations
    and actions, and its references (drawn by reset)."""

    signals: ClassVar[dict[str, tuple[str, str]]] = {}
    observations: ClassVar[tuple[str, ...]] = ()
    actions: ClassVar[tuple[str, ...]] = ("deltae", "deltaa", "deltar")

    def __init__(self, spec, simulation) -> None:
        self.spec = spec
        inputs = simulation.input_names
        power = next((n for n in POWER_INPUTS if n in inputs), POWER_INPUTS[0])
        self.actions = tuple(power if n == POWER else n for n in type(self).actions)

    def reset(self, simulation, initial: Signals, rng: np.random.Generator) -> None:
        """Draw the references of every member from its initial signals (simulation: the
        stepping.Simulation just reset)."""

    def values(self, signals: Signals) -> dict[str, np.ndarray]:
        """The task's signals of every member, (members,) arrays."""
        raise NotImplementedError

    def reward(self, values: dict[str, np.ndarray]) -> np.ndarray:
        """The reward of every member from its task signals."""
        raise NotImplementedError


class Attitude(Task):
    signals: ClassVar[dict[str, tuple[str, str]]] = {
        "theta_error": ("rad", "pitch attitude θ − θref"),
        "phi_error": ("rad", "bank angle φ − φref"),
    }
    observations = ("V", "alpha", "beta", "p", "q", "r", "theta", "phi",
                    "theta_error", "phi_error")  # fmt: skip

    def reset(self, simulation, initial: Signals, rng: np.random.Generator) -> None:
        n = len(initial["theta"])
        self.theta_ref = initial["theta"] + _draw(self.spec.pitch_deg, rng, n) * DEG
        self.phi_ref = _draw(self.spec.roll_deg, rng, n) * DEG

    def values(self, signals: Signals) -> dict[str, np.ndarray]:
        return {
            "theta_error": signals["theta"] - self.theta_ref,
            "phi_error": signals["phi"] - self.phi_ref,
        }

    def reward(self, values: dict[str, np.ndarray]) -> np.ndarray:
        scale = self.spec.scale_deg * DEG
        return -((values["theta_error"] / scale) ** 2 + (values["phi_error"] / scale) ** 2)


class Altitude(Task):
    signals: ClassVar[dict[str, tuple[str, str]]] = {
        "H_error": ("m", "altitude H − Href"),
        "V_error": ("m/s", "airspeed V − V0 (the initial airspeed)"),
    }
    observations = ("V", "alpha", "q", "theta", "Hdot", "H_error", "V_error")
    actions = ("deltae", POWER)

    def reset(self, simulation, initial: Signals, rng: np.random.Generator) -> None:
        n = len(initial["H"])
        self.H_ref = initial["H"] + _draw(self.spec.altitude_change, rng, n)
        self.V_ref = initial["V"]

    def values(self, signals: Signals) -> dict[str, np.ndarray]:
        return {"H_error": signals["H"] - self.H_ref, "V_error": signals["V"] - self.V_ref}

    def reward(self, values: dict[str, np.ndarray]) -> np.ndarray:
        spec = self.spec
        return -(
            (values["H_error"] / spec.altitude_scale) ** 2
            + (values["V_error"] / spec.speed_scale) ** 2
        )


class ILS(Task):
    signals: ClassVar[dict[str, tuple[str, str]]] = {
        "loc_error": ("rad", "geometric localiser deviation Γ_loc, positive right of the course"),
        "gs_error": ("rad", "geometric glideslope deviation ε_gs, positive above the path"),
        "yf": ("m", "distance right of the runway centreline"),
        "d_gs": ("m", "distance above the glide path (perpendicular)"),
    }
    observations = ("V", "alpha", "beta", "p", "q", "r", "theta", "phi", "loc_error",
                    "gs_error", "yf", "d_gs")  # fmt: skip
    actions = ("deltae", "deltaa", "deltar", POWER)

    def __init__(self, spec: ILSTask, simulation) -> None:
        super().__init__(spec, simulation)
        ils = [name for name, aid in simulation.scenario.navaids.items() if aid.type == "ils"]
        if spec.navaid is None and len(ils) != 1:
            found = f"its ILS are {', '.join(ils)}" if ils else "it has no ILS in navaids"
            raise UsageError(f"task ils: the scenario needs one ILS, or task.navaid; {found}")
        if spec.navaid is not None and spec.navaid not in ils:
            raise UsageError(
                f"task.navaid {spec.navaid!r}: not an ILS of the scenario's navaids "
                f"({', '.join(ils) or 'none'})"
            )
        self.navaid = spec.navaid or ils[0]

    def reset(self, simulation, initial: Signals, rng: np.random.Generator) -> None:
        """The ILS of every member: placed from its own initial state, as `fdc sim` does
        (its parameter vector, navigation/layout.py)."""
        from ..navigation.signals import encode_navaids

        members = simulation.prepared_members
        self.prm = np.array(
            [encode_navaids(m.scenario.navaids, m.x0).row(self.navaid) for m in members]
        )

    def values(self, signals: Signals) -> dict[str, np.ndarray]:
        """The geometric deviations of navigation/ils.py (without the receiver's errors)."""
        from ..navigation.ils import ils_each

        ils = ils_each(signals["xe"], signals["ye"], signals["H"], self.prm)
        names = {"loc_error": "Gamma_loc", "gs_error": "eps_gs", "yf": "yf", "d_gs": "d_gs"}
        return {name: ils[own] for name, own in names.items()}

    def reward(self, values: dict[str, np.ndarray]) -> np.ndarray:
        from ..navigation.layout import FULL_SCALE_UA, ILS_SGS, ILS_SLOC

        # full scale [rad]: the indicator's full scale over the sensitivity
        loc_full = FULL_SCALE_UA / self.prm[:, ILS_SLOC]
        gs_full = FULL_SCALE_UA / self.prm[:, ILS_SGS]
        return -((values["loc_error"] / loc_full) ** 2 + (values["gs_error"] / gs_full) ** 2)


TASKS: dict[str, type[Task]] = {"attitude": Attitude, "altitude": Altitude, "ils": ILS}


def make_task(task, simulation) -> Task:
    """The task (a name or a mapping, task_spec) for a stepping.Simulation."""
    spec = task_spec(task)
    return TASKS[spec.type](spec, simulation)
