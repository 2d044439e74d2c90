"""gymnasium environments of a scenario: FlightVectorEnv (one ensemble member per
sub-environment, gymnasium.vector.VectorEnv) and FlightEnv (one aircraft, gymnasium.Env).

    envs = FlightVectorEnv("scenarios/oloop1-elevator-block.yaml", num_envs=256,
                           task={"type": "attitude", "pitch_deg": [-5, 5]})
    obs, infos = envs.reset(seed=1)                       # (256, n_obs) float32
    obs, rewards, terminations, truncations, infos = envs.step(actions)   # (256, n_act)

Built on stepping.Simulation: the scenario's aircraft, wind, turbulence, navigation, autopilot
and control laws run compiled between the calls; an action is held for 1/rate_hz s (a whole
number of model steps). Needs the `gym` extra (gymnasium). docs/python-api.md.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import ClassVar

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from ..errors import UsageError
from ..simulation import kernel
from ..simulation.layout import RECORDED
from .simulation import Simulation
from .tasks import Task, make_task

ENV_ID = "fdc/Flight-v0"

#: default action bounds: the largest increment on the trim input [rad; n rpm; pz inHg]
ACTION_BOUNDS = {"deltae": 0.175, "deltaa": 0.175, "deltar": 0.175, "deltaf": 0.175,
                 "n": 300.0, "pz": 5.0, "throttle": 0.2}  # fmt: skip

#: the observation space's bounds: the largest float32 (the signals have no common range)
UNBOUNDED = float(np.finfo(np.float32).max)


def signal_units() -> dict[str, str]:
    """The units of every recorded signal, by bare name and as group/name."""
    units: dict[str, str] = {}
    for group, blocks in RECORDED.items():
        for _, signals in blocks:
            for signal in signals:
                units.setdefault(signal.name, signal.units)
                units[f"{group}/{signal.name}"] = signal.units
    return units


class FlightVectorEnv(gymnasium.vector.VectorEnv):
    """An ensemble of num_envs aircraft flying one task: gymnasium's vector API.

    scenario: a scenario file, a mapping of scenario fields or a Scenario (its trim or
    initial state, ensemble variations, wind, turbulence, navaids, stop conditions; its
    time.step is the model step and time.duration the episode length); num_envs: the
    members (default: the scenario's ensemble); task: "attitude", "altitude", "ils" or a
    mapping with its settings (stepping/tasks.py); observations: signal names (the
    simulation's signals, bare or group/name, and the task's; default: the task's list);
    actions: input names (the aircraft's: the Beaver's deltae, deltaa, deltar, deltaf, n,
    pz, the F-16's deltae, deltaa, deltar, throttle; default: the task's, whose engine
    control is the aircraft's: n or throttle),
    each action in [-1, 1] times its bound in action_bounds (SI: rad, rpm, inHg, 1) added to
    the trim input; rate_hz: actions per simulated second (the model rate over a whole
    number). Observations are float32 in SI units and radians.

    Episodes end with termination when a member stops (a model-validity guard or a stop
    condition of the scenario: infos["stop_reason"]) and with truncation of every member at
    time.duration. Autoreset is next-step (metadata["autoreset_mode"]): the step after a
    member's termination puts it back in its initial state (its action ignored, reward 0)
    while the others fly on; the step after the truncation resets every member, redrawn with
    a seed from the environment's random generator. Same seed, same trajectories.
    """

    metadata: ClassVar[dict] = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, scenario, num_envs: int | None = None, task="attitude", *,
                 observations: Sequence[str] | None = None,
                 actions: Sequence[str] | None = None,
                 action_bounds: Mapping[str, float] | None = None, rate_hz: float = 10.0,
                 base_dir=None, aircraft=None, allow_large: bool = False):  # fmt: skip
        self.simulation = Simulation(scenario, num_envs, base_dir, aircraft=aircraft,
                                     allow_large=allow_large)  # fmt: skip
        sim = self.simulation
        self.num_envs = sim.members
        self.task: Task = make_task(task, sim)
        self.rate_hz = float(rate_hz)
        self.model_steps = sim._controller_steps(rate_hz)  # per environment step
        self.observation_names = self._observation_names(observations)
        self.action_names, self.action_scale = self._actions(actions, action_bounds)
        self.observation_units = self._units()
        self._layout_observations()
        self.single_observation_space = spaces.Box(
            -UNBOUNDED, UNBOUNDED, (len(self.observation_names),), np.float32
        )
        self.single_action_space = spaces.Box(-1.0, 1.0, (len(self.action_names),), np.float32)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._pending = np.zeros(self.num_envs, dtype=bool)  # terminated: restart next step
        self._ended = True  # the episode is over (before the first reset, after truncation)

    # --- configuration -----------------------------------------------------------------------

    def _observation_names(self, names) -> list[str]:
        names = list(self.task.observations if names is None else names)
        known = set(self.simulation.signals) | set(self.task.signals)
        unknown = [n for n in names if n not in known]
        if unknown or not names:
            raise UsageError(
                f"observations: {', '.join(map(repr, unknown)) or 'none given'}: give names of "
                f"the simulation's signals (docs/signals.md) or the task's "
                f"({', '.join(self.task.signals)})"
            )
        return names

    def _actions(self, names, bounds) -> tuple[list[str], np.ndarray]:
        inputs = self.simulation.input_names
        names = list(self.task.actions if names is None else names)
        defaults = {n: b for n, b in ACTION_BOUNDS.items() if n in inputs}
        bounds = {**defaults, **(bounds or {})}
        problems = [f"actions: {n!r} is not an input ({', '.join(inputs)})"
                    for n in [*names, *bounds] if n not in inputs]  # fmt: skip
        if not names or len(set(names)) != len(names):
            problems.append("actions: one or more input names, each once")
        problems += [f"action_bounds: {n}: a positive number, not {b!r}" for n, b in bounds.items()
                     if isinstance(b, bool) or not isinstance(b, (int, float)) or not b > 0
                     or not np.isfinite(b)]  # fmt: skip
        if problems:
            raise UsageError("\n".join(dict.fromkeys(problems)))
        return names, np.array([float(bounds[n]) for n in names])

    def _layout_observations(self) -> None:
        """Where each observation comes from: the task's signals, the simulation's."""
        names = self.observation_names
        self._task_positions = [(j, n) for j, n in enumerate(names) if n in self.task.signals]
        self._signal_positions = [j for j, n in enumerate(names) if n not in self.task.signals]
        self._signal_names = [names[j] for j in self._signal_positions]
        inputs = self.simulation.input_names
        self._action_columns = [inputs.index(n) for n in self.action_names]

    def _units(self) -> list[str]:
        units = signal_units()
        for name, (unit, _) in self.task.signals.items():
            units[name] = unit
        return [units.get(name, "") for name in self.observation_names]

    # --- the gymnasium API -------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Every member back to its initial state, the ensemble and the task's references
        drawn for `seed` (None: the scenario's seed the first time, then one drawn from the
        environment's generator). Returns (observations, infos)."""
        if options:
            raise UsageError(f"reset options: none are taken, not {', '.join(options)}")
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer))
                                 or seed < 0):  # fmt: skip
            raise UsageError(f"seed: a whole number from 0 (one for the ensemble), not {seed!r}")
        if seed is None and self._np_random is None:
            seed = self.simulation.scenario.seed
        super().reset(seed=seed)
        self._reset_all(seed if seed is not None else int(self.np_random.integers(2**31)))
        return self._observe(self._task_values()), {}

    def _reset_all(self, seed: int) -> None:
        self.simulation.reset(seed=seed)
        self.task.reset(self.simulation, self.simulation.signals, self.np_random)
        self._pending[:] = False
        self._ended = False

    def step(self, actions):
        """Hold the actions (num_envs, n_actions) in [-1, 1] for 1/rate_hz s: returns
        (observations, rewards, terminations, truncations, infos)."""
        n = self.num_envs
        if self._ended:  # the step after the truncation: a new episode for every member
            seed = int(self.np_random.integers(2**31))
            self._reset_all(seed)
            none = np.zeros(n, dtype=bool)
            return self._observe(self._task_values()), np.zeros(n), none, none.copy(), {}
        sim, run = self.simulation, self.simulation._run
        actions = np.asarray(actions, dtype=float)
        if actions.shape != (n, len(self.action_names)) or not np.isfinite(actions).all():
            raise UsageError(
                f"actions: shape {actions.shape}, not ({n}, {len(self.action_names)}) "
                f"(members, {', '.join(self.action_names)}), or not finite"
            )
        run.ensemble.command[:, self._action_columns] = (
            np.clip(actions, -1.0, 1.0) * self.action_scale
        )
        sim._commands_changed()
        status = run.status[:, kernel.ST_REASON]
        was_stopped = status != 0
        restart = self._pending
        sim._advance(min(run.steps_done + self.model_steps, run.n_steps))
        if restart.any():
            sim.restart(restart)
        values = self._task_values()
        rewards = self.task.reward(values)
        terminated = (status != 0) & ~was_stopped
        rewards[restart] = 0.0
        self._pending = terminated.copy()
        end = run.steps_done >= run.n_steps
        truncated = np.full(n, end) & ~terminated
        self._ended = end
        return (self._observe(values), rewards, terminated, truncated,
                self._infos(terminated))  # fmt: skip

    def _task_values(self) -> dict[str, np.ndarray]:
        """The task's signals (from the state vector alone when it holds every one read)."""
        self._signals = self.simulation.signals
        return self.task.values(self._signals)

    def _observe(self, values: dict[str, np.ndarray]) -> np.ndarray:
        obs = np.empty((self.num_envs, len(self.observation_names)), dtype=np.float32)
        if self._signal_names:
            obs[:, self._signal_positions] = self._signals.table(self._signal_names)
        for j, name in self._task_positions:
            obs[:, j] = values[name]
        return obs

    def _infos(self, terminated: np.ndarray) -> dict:
        if not terminated.any():
            return {}
        reasons = np.full(self.num_envs, "", dtype=object)
        for i in np.flatnonzero(terminated):
            reasons[i] = self.simulation.stop_reason(int(i))
        return {"stop_reason": reasons, "_stop_reason": terminated.copy()}

    def close(self, **kwargs) -> None:
        self.closed = True

    def __repr__(self) -> str:
        return (
            f"<FlightVectorEnv {self.task.spec.type}: {self.num_envs} members, "
            f"{self.rate_hz:g} Hz over {1 / self.simulation.dt:g} Hz, "
            f"observations {', '.join(self.observation_names)}; "
            f"actions {', '.join(self.action_names)}>"
        )


class FlightEnv(gymnasium.Env):
    """One aircraft flying a task (FlightVectorEnv of one member; the same settings):
    observations (n_obs,) float32, actions (n_actions,) in [-1, 1], reward a float."""

    metadata: ClassVar[dict] = {"render_modes": []}

    def __init__(self, scenario, task="attitude", **settings):
        self.vector = FlightVectorEnv(scenario, 1, task, **settings)
        self.observation_space = self.vector.single_observation_space
        self.action_space = self.vector.single_action_space

    @property
    def simulation(self) -> Simulation:
        return self.vector.simulation

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """(observation, info): the aircraft in its initial state (FlightVectorEnv.reset)."""
        super().reset(seed=seed)
        obs, _ = self.vector.reset(seed=seed, options=options)
        return obs[0], {"t": self.simulation.t}

    def step(self, action):
        """(observation, reward, terminated, truncated, info) after 1/rate_hz s."""
        obs, rewards, terminated, truncated, infos = self.vector.step(np.reshape(action, (1, -1)))
        info = {"t": self.simulation.t}
        if "stop_reason" in infos:
            info["stop_reason"] = str(infos["stop_reason"][0])
        return obs[0], float(rewards[0]), bool(terminated[0]), bool(truncated[0]), info


def register() -> None:
    """Register fdc/Flight-v0 with gymnasium (gymnasium.make and make_vec with
    vectorization_mode="vector_entry_point"); done on import of this module."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(
            ENV_ID,
            entry_point=f"{__name__}:FlightEnv",
            vector_entry_point=f"{__name__}:FlightVectorEnv",
            disable_env_checker=False,
        )


register()
