"""The blocks compiled as code of their own (control/generated.py) against the block
interpreter (block_kernels.py): the same signals to the bit, for every block kind, blocks
computed before and after the aircraft model, a closed loop through an actuator, and an
ensemble whose members' parameters differ. And the cases the interpreter keeps."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from fdc_cli import simulate
from fdc_cli.control import generated
from fdc_cli.control.generated import module_source
from fdc_cli.formats.resources import resolve_resources
from fdc_cli.model._jit import JIT_ENABLED
from fdc_cli.simulation import compilation
from fdc_cli.simulation.run import PreparedRun
from fdc_cli.simulation.scenario import Scenario

from .harness import scenario
from .test_blocks import CONTINUOUS

pytestmark = pytest.mark.skipif(not JIT_ENABLED, reason="compiled code only")

EVERY_KIND = copy.deepcopy(CONTINUOUS)
EVERY_KIND["blocks"].update({
    "noisy": {"type": "noise", "input": "wave", "standard_deviation": 0.3, "sample_time": 0.05},
    "poly": {"type": "polynomial", "input": "slow", "coefficients": [0.5, -1.0, 0.25, 0.1]},
    # more breakpoints than generated.SCAN_LIMIT: the bisection's call
    "look_long": {"type": "lookup", "inputs": ["slow"],
                  "breakpoints": [[-1.0 + 0.125 * k for k in range(17)]],
                  "values": [math.sin(k) for k in range(17)]},
    **{f"f_{name}": {"type": "function", "input": "slow", "function": name}
       for name in ("sin", "atan", "tanh", "exp", "sqrt", "abs", "sign", "square", "reciprocal",
                    "log", "asin")},
    # after the aircraft model: reads its derivatives and outputs
    "qdot_gain": {"type": "gain", "input": "qdot", "gain": 0.1},
    "gamma_lag": {"type": "first_order", "input": "gamma", "time_constant": 0.4},
    # a closed loop: pitch damper and attitude hold on the elevator, through an actuator
    "theta_error": {"type": "sum", "inputs": ["theta_ref", "-theta"]},
    "attitude": {"type": "pid", "input": "theta_error", "kp": -1.5, "ki": -0.3, "kd": -0.2,
                 "derivative_filter_hz": 4, "output_limits_deg": [-10, 10],
                 "anti_windup": "back_calculation"},
    "damper": {"type": "transfer_function", "input": "q", "num": [-0.8, 0.0], "den": [1.0, 2.0]},
    "elevator": {"type": "sum", "inputs": ["attitude", "damper"]},
})  # fmt: skip
EVERY_KIND["references"].update({  # a piece of every kind (the others are in CONTINUOUS)
    "blocky": {"pieces": [{"type": "block", "start": 0.2, "duration": 0.5, "amplitude": 2.0},
                          {"type": "doublet", "start": 0.4, "half_duration": 0.3, "amplitude": -1},
                          {"type": "3211", "start": 0.1, "unit_duration": 0.2, "amplitude": 0.5}]},
    "swept": {"initial": 0.25,
              "pieces": [{"type": "chirp", "start": 0.3, "duration": 2, "amplitude": 1.0,
                          "f0_hz": 0.2, "f1_hz": 3.0, "sweep": "logarithmic"},
                         {"type": "chirp", "start": 0.0, "duration": 2, "amplitude": 0.5,
                          "f0_hz": 0.5, "f1_hz": 2.0},
                         {"type": "sine_sweep", "start": 0.5, "duration": 2.0, "amplitude": 1.0,
                          "f_min_hz": 0.3, "f_max_hz": 4.0, "fade_in": 0.3, "fade_out": 0.4}]},
    "limited": {"pieces": [{"type": "rate_limited_step", "start": 0.5, "amplitude": -1.0,
                            "rate": 2.0},
                           {"type": "table", "time": [0.2, 0.5, 1.5],
                            "value": [0.0, 1.0, -0.5]},
                           {"type": "table", "time": [0.0, 0.7, 1.0],
                            "value": [1.0, 2.0, 3.0], "interpolation": "hold"}]},
})  # fmt: skip
EVERY_KIND["blocks"]["reads_references"] = {"type": "sum", "inputs": ["blocky", "swept", "limited"]}
EVERY_KIND["references"]["theta_ref"] = {
    "initial": "trim theta",
    "pieces": [{"type": "step", "start": 0.5, "amplitude_deg": 2}],
}
EVERY_KIND["blocks"]["rudder_wave"] = {"type": "gain", "input": "wave", "gain": 0.02}
EVERY_KIND["blocks"]["aileron_wave"] = {"type": "gain", "input": "slow", "gain": 0.01}
# each kind of output: through a first- and a second-order actuator, direct and negated
EVERY_KIND["outputs"] = {"deltae": "elevator", "deltar": "rudder_wave", "deltaa": "-aileron_wave"}
EVERY_KIND["actuators"] = {
    "deltae": {"type": "first_order", "time_constant": 0.05, "rate_limit_deg_s": 30},
    "deltar": {"type": "second_order", "natural_frequency_hz": 3.0, "damping": 0.5,
               "rate_limit_deg_s": 20, "limits_deg": [-1.0, 0.5]},
}  # fmt: skip


def prepared(control: dict) -> PreparedRun:
    """The run of `control`, as compilation.prepare leaves it."""
    data = Scenario.model_validate(scenario(control))
    run = PreparedRun(data, resolve_resources(data))
    assert run.control.compiled == 0  # (until prepared)
    compilation.prepare(run)
    return run


def interpreted(monkeypatch):
    """From here on, runs leave the blocks to the interpreter."""
    monkeypatch.setattr(generated, "with_compiled_blocks", lambda control, announce=None: control)


def assert_same_bits(a, b):
    assert a.signal_names() == b.signal_names()
    for group, signals in a.groups.items():
        for name, values in signals.items():
            other = b.groups[group][name]
            assert values.tobytes() == other.tobytes(), f"{group}/{name} differs"


def test_every_block_kind_computes_what_the_interpreter_computes(monkeypatch):
    control = prepared(EVERY_KIND).control
    assert control.compiled == 1
    source = module_source(control)
    assert "j = 1 if p[" in source  # the short tables' search written out,
    assert "_interval(P, 0," in source  # the long one's bisection called
    data = scenario(EVERY_KIND, duration=3.0, record=["states", "inputs", "control"])
    compiled = simulate(data)
    assert np.ptp(compiled["theta"]) > 1e-3  # the loop closes: the aircraft moves
    interpreted(monkeypatch)
    assert_same_bits(compiled, simulate(data))


def test_an_ensemble_with_varied_parameters_shares_one_compiled_function(monkeypatch):
    data = scenario(EVERY_KIND, duration=1.0, record=["states", "control"])
    data["ensemble"] = {"members": 3, "vary": [
        {"path": "control.blocks.attitude.kp", "values": [-1.0, -1.5, -2.5]},
        {"path": "control.blocks.gamma_lag.time_constant", "values": [0.2, 0.4, 0.8]},
    ]}  # fmt: skip
    compiled = simulate(data)
    assert np.ptp(compiled["attitude"][:, -1]) > 0.0  # the members differ
    interpreted(monkeypatch)
    assert_same_bits(compiled, simulate(data))


def test_the_source_is_written_for_a_structure_and_refused_otherwise():
    control = {
        "blocks": {"k": {"type": "gain", "input": "q", "gain": 2.0},
                   "lag": {"type": "first_order", "input": "k", "time_constant": 0.5}},
        "outputs": {"deltae": "lag"},
    }  # fmt: skip
    c = prepared(control).control
    assert c.compiled == 1
    source = module_source(c)
    assert "def early" in source and "def late" in source
    assert "bus[" in source and "= y[4]" in source  # copies q, the one signal read
    assert module_source(c) == source  # the same text: one file
    two = c._replace(
        **{
            name: np.concatenate([getattr(c, name)] * 2)
            for name in ("blocks", "wires", "params", "ref_pieces", "actuators")
        }
    )
    assert module_source(two) is not None
    blocks = two.blocks.copy()
    blocks[1, 0, 0] = 1.0  # another kind of block in the second member: not one structure
    assert module_source(two._replace(blocks=blocks)) is None


def test_a_discrete_controller_keeps_the_interpreter():
    control = {"sample_rate_hz": 20,
               "blocks": {"k": {"type": "gain", "input": "q", "gain": 2.0}},
               "outputs": {"deltae": "k"}}  # fmt: skip
    assert prepared(control).control.compiled == 0


def test_an_engine_state_and_rate_are_read_as_the_interpreter_reads_them(monkeypatch):
    # the F-16's engine power level follows the controller's states in y, its rate the
    # derivatives: the compiled code indexes both from the controller's first state
    control = {
        "references": {"throttle_step": {"pieces": [{"type": "step", "start": 0.2,
                                                     "amplitude": 0.1}]}},
        "blocks": {"pow_read": {"type": "gain", "input": "pow", "gain": 1.0},
                   "powdot_read": {"type": "gain", "input": "powdot", "gain": 1.0},
                   "lag": {"type": "first_order", "input": "powdot_read", "time_constant": 0.1},
                   "throttle_cmd": {"type": "gain", "input": "throttle_step", "gain": 1.0}},
        "outputs": {"throttle": "throttle_cmd"},
    }  # fmt: skip
    data = {"aircraft": "f16", "initial": {"trim": {"speed": 153.0, "altitude": 1524}},
            "time": {"duration": 2.0, "step": 0.01, "output_interval": 0.01},
            "record": ["states", "control"], "control": control}  # fmt: skip
    compiled = simulate(data)
    assert np.ptp(compiled["pow"]) > 1.0  # the throttle step moves the engine
    assert compiled["pow_read"].tobytes() == compiled["pow"].tobytes()
    assert np.ptp(compiled["powdot_read"]) > 1.0
    interpreted(monkeypatch)
    assert_same_bits(compiled, simulate(data))
