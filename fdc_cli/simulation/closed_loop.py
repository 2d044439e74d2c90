"""Closed-loop linearisation of a scenario at a chosen time (autopilot and all components).

The scenario is simulated up to `time`; there the combined state derivative of the run (the
aircraft, the autopilot's filters, actuators and Padé delays, turbulence filters, ...) is
differentiated with respect to the combined state by central differences, with the
autopilot's discrete state (modes, references, held samples) and the noise frozen. The
eigenvalues of that Jacobian are the closed-loop modes that the control laws achieve.
"""

from __future__ import annotations

import re

import numpy as np

from ..analysis.linearize import LinearModel
from . import integrators, kernel
from .resources import Resources
from .run import PreparedRun
from .scenario import Scenario

#: States left out of the modal analysis: they feed nothing back (pure integrators of motion).
_PASSIVE = ("xe", "ye", "ground")


def closed_loop_point(scenario: Scenario, resources: Resources, time: float):
    """Simulate to `time` [s]; return (t, y, f, names): the combined state there, its
    derivative function f(y) with the autopilot's discrete state and the noise frozen, and
    the state names."""
    dt = scenario.time.step
    steps = max(1, round(time / dt))
    data = scenario.model_dump(exclude_none=True, exclude={"ensemble"})
    data["time"] = {"duration": steps * dt, "step": dt}
    data["record"] = ["states"]
    run = PreparedRun(Scenario.model_validate(data), resources)
    integrators.integrate_fixed(run)
    if run.status[0, kernel.ST_REASON] != 0:
        raise ValueError(f"the run stopped before t = {time:g} s")
    noise = run.noise_at_step(0, steps)
    t = steps * dt

    def f(state):
        return run.derivative(0, t, state, noise)

    return t, run.state[0].copy(), f, run.state_names


def closed_loop_model(
    scenario: Scenario, resources: Resources, time: float, *, step: float = 1e-6
) -> LinearModel:
    """The closed-loop state matrix A at `time` [s] as a LinearModel (no inputs or outputs).

    States: the aircraft's (without xe, ye), then every component state by name. The
    Jacobian uses central differences with steps step * max(1, |y_j|).
    """
    t, y, f, names = closed_loop_point(scenario, resources, time)
    n = y.size
    A = np.empty((n, n))
    for j in range(n):
        h = step * max(1.0, abs(y[j]))
        plus, minus = y.copy(), y.copy()
        plus[j] += h
        minus[j] -= h
        A[:, j] = (f(plus) - f(minus)) / (2.0 * h)
    keep = [i for i, name in enumerate(names) if name not in _PASSIVE]
    A = A[np.ix_(keep, keep)]
    states = tuple(names[i] for i in keep)
    empty = np.zeros((len(keep), 0))
    return LinearModel(
        A,
        empty,
        np.zeros((0, len(keep))),
        np.zeros((0, 0)),
        states,
        (),
        (),
        info={"time": t, "scheme": "central", "closed_loop": True},
    )


def closed_loop_modes(model: LinearModel) -> list:
    """The closed-loop modes, named from their participation factors.

    Modes dominated by the aircraft's states keep the flight-mechanics names (short period,
    phugoid, ...); modes dominated by a component's states are named after that state
    (e.g. "autopilot: actuator_e0", "control: pitch_pid.integral",
    "control: actuator_deltae.position"). Returns fdc_cli.analysis.modes.Mode objects.
    """
    from dataclasses import replace

    from ..analysis.modes import modes as named_modes
    from ..model.signals import ANY_STATE_NAMES

    aircraft = set(ANY_STATE_NAMES)
    result = []
    for mode in named_modes(model.A, model.states):
        # the mode's own participation factors (a match by eigenvalue would confuse the
        # repeated zero eigenvalues of integrators: heading, a PID's unused filter, ...)
        share = mode.participation
        total = max(sum(share.values()), 1e-300)
        if sum(v for n, v in share.items() if n in aircraft) >= 0.5 * total:
            result.append(mode)
            continue
        dominant = max((n for n in share if n not in aircraft), key=share.__getitem__)
        group, _, state = dominant.partition("_")
        label = {"ap": "autopilot"}.get(group, group)
        result.append(replace(mode, name=f"{label}: {state}" if state else dominant))
    # number repeated names again, in order (the open-loop naming counted renamed modes too)
    seen: dict[str, int] = {}
    for i, mode in enumerate(result):
        base = re.sub(r" \d+$", "", mode.name)
        seen[base] = seen.get(base, 0) + 1
        result[i] = replace(mode, name=base if seen[base] == 1 else f"{base} {seen[base]}")
    return result
