"""The gymnasium environments: gymnasium's own checker, the spaces, determinism by seed, the
rewards against deviations computed by hand (and, for the ILS, by the navigation kernels), a
trimmed aircraft left alone, and a guard that ends a member's episode."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from fdc_cli.errors import UsageError  # noqa: E402
from fdc_cli.stepping.environment import ENV_ID, FlightEnv, FlightVectorEnv  # noqa: E402

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
DEG = math.pi / 180


def level(duration: float = 20.0) -> dict:
    """A level trim at 45 m/s, 609.6 m (OLOOP1's, without its elevator block)."""
    return {"initial": {"trim": {"speed": 45, "altitude": 609.6}},
            "time": {"duration": duration, "step": 0.01, "output_interval": 0.1}}  # fmt: skip


def test_the_single_aircraft_environment_passes_check_env_without_a_warning():
    from gymnasium.utils.env_checker import check_env

    env = gymnasium.make(ENV_ID, scenario=level(5.0), task="attitude")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    assert isinstance(env.unwrapped, FlightEnv)


def test_the_vector_environment_has_batched_spaces_of_named_signals():
    spread = {**level(2.0), "ensemble": {"members": 4, "vary": [
        {"path": "initial.trim.speed", "uniform": [40.0, 50.0]}]}}  # fmt: skip
    envs = FlightVectorEnv(spread, num_envs=4, task={"type": "altitude"},
                           observations=["V", "alpha", "q", "theta", "H", "H_error"],
                           actions=["deltae", "deltaa", "deltar", "n"])  # fmt: skip
    assert envs.num_envs == 4 and envs.metadata["autoreset_mode"].value == "NextStep"
    assert envs.observation_space.shape == (4, 6) and envs.action_space.shape == (4, 4)
    assert envs.single_action_space.low.tolist() == [-1.0] * 4
    assert envs.observation_units == ["m/s", "rad", "rad/s", "rad", "m", "m"]
    assert envs.action_scale.tolist() == [0.175, 0.175, 0.175, 300.0]  # [rad, rad, rad, rpm]
    obs, infos = envs.reset(seed=3)
    assert obs.dtype == np.float32 and obs.shape == (4, 6) and obs in envs.observation_space
    assert infos == {}
    drawn = [m.scenario.initial.trim.speed for m in envs.simulation.prepared_members]
    np.testing.assert_allclose(obs[:, 0], drawn, rtol=1e-6)  # each member trimmed at its V
    assert np.ptp(obs[:, 0]) > 1.0 and (obs[:, 5] == 0).all()  # H_error: H0 is the reference
    envs.action_space.seed(0)
    obs, rewards, terminated, truncated, infos = envs.step(envs.action_space.sample())
    assert obs.dtype == np.float32 and obs in envs.observation_space
    assert rewards.shape == (4,) and rewards.dtype == np.float64
    assert terminated.dtype == bool and truncated.dtype == bool and not terminated.any()
    assert envs.simulation.t == pytest.approx(0.1)  # 10 Hz over the 100 Hz model
    for _ in range(19):
        *_, truncated, _ = envs.step(np.zeros((4, 4)))
    assert truncated.all()  # at time.duration


def test_same_seed_same_trajectories_in_turbulence_with_a_drawn_reference():
    def fly(envs, seed):
        obs, _ = envs.reset(seed=seed)
        envs.action_space.seed(seed)
        trajectory, rewards = [obs], []
        for _ in range(30):
            obs, reward, *_ = envs.step(envs.action_space.sample())
            trajectory.append(obs)
            rewards.append(reward)
        return np.array(trajectory), np.array(rewards)

    task = {"type": "attitude", "pitch_deg": [-5.0, 5.0], "roll_deg": [-20.0, 20.0]}
    envs = FlightVectorEnv(SCENARIOS / "oloop2-dryden.yaml", num_envs=3, task=task)
    first, rewards = fly(envs, 11)
    again, rewards_again = fly(FlightVectorEnv(SCENARIOS / "oloop2-dryden.yaml", 3, task), 11)
    np.testing.assert_array_equal(first, again)
    np.testing.assert_array_equal(rewards, rewards_again)
    other, _ = fly(envs, 12)
    assert not np.array_equal(first[:, :, 9], other[:, :, 9])  # other references (phi_error)
    assert not np.array_equal(first[1:, :, 0], other[1:, :, 0])  # other turbulence (V)


def test_a_task_s_default_actions_name_the_aircraft_s_own_engine_control():
    beaver = FlightVectorEnv(level(1.0), num_envs=2, task="altitude")
    assert beaver.action_names == ["deltae", "n"]
    jet = FlightVectorEnv(SCENARIOS / "f16" / "level-flight.yaml", num_envs=2, task="altitude")
    assert jet.action_names == ["deltae", "throttle"]
    assert jet.action_scale.tolist() == [0.175, 0.2]  # [rad, 1]
    jet.reset(seed=0)
    throttle = jet.simulation.signals["throttle"]
    jet.step(np.array([[0.0, 0.5], [0.0, -0.5]]))
    assert np.allclose(jet.simulation.signals["throttle"] - throttle, [0.1, -0.1], atol=1e-15)


def test_attitude_and_altitude_rewards_are_the_scaled_squared_deviations():
    task = {"type": "attitude", "pitch_deg": 2.0, "roll_deg": 10.0, "scale_deg": 5.0}
    env = FlightEnv(level(), task, observations=["theta", "phi", "theta_error", "phi_error"])
    obs, _ = env.reset(seed=0)
    assert obs[2] == pytest.approx(-2 * DEG, rel=1e-6)  # θ − (θ0 + 2°), trimmed
    assert obs[3] == pytest.approx(-10 * DEG, rel=1e-6)  # φ0 = 0
    _, reward, *_ = env.step(np.zeros(3))
    assert reward == pytest.approx(-((2 / 5) ** 2 + (10 / 5) ** 2), abs=1e-6)  # −4.16
    task = {"type": "altitude", "altitude_change": 15.0, "altitude_scale": 10.0}
    env = FlightEnv(level(), task)
    env.reset(seed=0)
    env.simulation.set_state(V=env.simulation.state["V"] + 1.0)  # 1 m/s fast
    _, reward, *_ = env.step(np.zeros(2))
    # H − Href = −15 m over 10 m; V − V0 ≈ 1 m/s over 5 m/s (0.1 s of deceleration later)
    assert reward == pytest.approx(-(1.5**2 + 0.2**2), abs=2e-3)


def test_ils_rewards_are_the_deviations_in_full_scale_dots_of_the_navigation_signals():
    envs = FlightVectorEnv(SCENARIOS / "ils-straight-in.yaml", num_envs=2, task="ils")
    envs.reset(seed=0)
    sim = envs.simulation
    # heading 270°: right of the course is north (+xe)
    sim.set_state(xe=sim.state["xe"] + np.array([30.0, -60.0]), H=sim.state["H"] + [5.0, -8.0])
    for _ in range(5):
        obs, rewards, *_ = envs.step(np.zeros((2, 4)))
    names = envs.observation_names
    loc, gs = obs[:, names.index("loc_error")], obs[:, names.index("gs_error")]
    nav = sim.results().groups["navigation/RWY27"]  # the compiled navigation kernels
    np.testing.assert_allclose(loc, nav["Gamma_loc"][:, -1], rtol=1e-5)
    np.testing.assert_allclose(gs, nav["eps_gs"][:, -1], rtol=1e-5)
    assert loc[1] < 0 < loc[0] and gs[1] < 0 < gs[0]  # right and above; left and below
    ils = sim.scenario.navaids["RWY27"]
    loc_full = 150 / (1.4 * ils.localizer_distance)  # [rad] 150 µA at S_loc = 1.4·x_loc
    gs_full = 150 * 3 * DEG / 625  # [rad] 150 µA at S_gs = 625/|γ|
    expected = -((loc.astype(float) / loc_full) ** 2 + (gs.astype(float) / gs_full) ** 2)
    np.testing.assert_allclose(rewards, expected, rtol=1e-5)


def test_a_trimmed_aircraft_left_alone_stays_trimmed_and_the_episode_ends_at_the_duration():
    env = FlightEnv(level(20.0), "attitude", observations=["V", "alpha", "q", "theta", "H"])
    start, _ = env.reset(seed=0)
    steps, terminated, truncated = 0, False, False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, _ = env.step(np.zeros(3))
        steps += 1
        assert reward > -1e-9
    assert steps == 200 and truncated and not terminated  # 20 s at 10 Hz
    np.testing.assert_allclose(obs[:4], start[:4], atol=1e-5)  # [m/s, rad, rad/s, rad]
    assert abs(obs[4] - start[4]) < 0.01  # [m]
    env.reset(seed=0)
    for _ in range(5):
        obs, *_ = env.step(np.array([-0.5, 0.0, 0.0]))  # 5° trailing edge up
    assert obs[2] > 0.01 and obs[3] > start[3]  # the nose comes up [rad/s, rad]


def test_a_guard_terminates_its_member_which_restarts_at_the_next_step():
    envs = FlightVectorEnv(level(), num_envs=2, task="attitude")
    initial, _ = envs.reset(seed=0)
    envs.step(np.zeros((2, 3)))
    envs.simulation.set_state(V=95.0, member=1)  # beyond the Beaver's 90 m/s guard
    obs, rewards, terminated, truncated, infos = envs.step(np.zeros((2, 3)))
    assert terminated.tolist() == [False, True] and not truncated.any()
    assert infos["_stop_reason"].tolist() == [False, True]
    assert infos["stop_reason"][1].startswith("model validity: airspeed V above 90")
    obs, rewards, terminated, truncated, infos = envs.step(np.ones((2, 3)))
    np.testing.assert_array_equal(obs[1], initial[1])  # back in its initial state
    assert rewards[1] == 0.0 and not terminated.any() and infos == {}
    assert envs.simulation.t == pytest.approx(0.3)  # the other member flew on
    assert not envs.simulation.stopped.any()


def test_bad_settings_are_clear_errors():
    with pytest.raises(UsageError, match="observations: 'speed': give names of the simul"):
        FlightEnv(level(1.0), observations=["speed"])
    with pytest.raises(UsageError, match=r"actions: 'throttle' is not an input \(deltae"):
        FlightEnv(level(1.0), actions=["throttle"])
    with pytest.raises(UsageError, match="action_bounds: deltae: a positive number, not -1"):
        FlightEnv(level(1.0), action_bounds={"deltae": -1})
    with pytest.raises(UsageError, match=r"task ils: the scenario needs one ILS, or task\.navaid"):
        FlightEnv(level(1.0), "ils")
    with pytest.raises(UsageError, match=r"task\.scale_deg: Input should be greater than 0"):
        FlightEnv(level(1.0), {"type": "attitude", "scale_deg": 0})
    with pytest.raises(UsageError, match="task: one of attitude, altitude, ils"):
        FlightEnv(level(1.0), "landing")
    with pytest.raises(UsageError, match="rate_hz = 30: the controller runs every whole"):
        FlightEnv(level(1.0), rate_hz=30)
    env = FlightEnv(level(1.0))
    env.reset()
    with pytest.raises(UsageError, match=r"actions: shape \(1, 2\), not \(1, 3\)"):
        env.step(np.zeros(2))
