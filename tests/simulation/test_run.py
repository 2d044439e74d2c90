"""The engine API: layouts, the prepared run, stepping it, the stop table."""

import math

import numpy as np
import pytest

from fdc_cli.formats.aircraft_file import load_aircraft
from fdc_cli.formats.resources import resolve_resources
from fdc_cli.model.signals import INPUTS, OUTPUTS, STATE_NAMES, STATES
from fdc_cli.simulation import integrators, kernel
from fdc_cli.simulation.layout import (
    GROUND,
    RECORDED,
    SIGNALS,
    group_columns,
    state_layout,
    state_names,
)
from fdc_cli.simulation.run import PreparedRun
from fdc_cli.simulation.scenario import Scenario
from fdc_cli.simulation.stops import guard_conditions, stop_table

GUSTY = {
    "initial": {"trim": {"speed": 45, "altitude": 300}},
    "time": {"duration": 4, "step": 0.01},
    "inputs": {"deltae": [{"type": "doublet", "start": 0.5, "half_duration": 0.5,
                           "amplitude_deg": 2}]},
    "wind": {"components": [
        {"type": "gust", "amplitude": 3.0, "length": 40, "axis": "up", "start_time": 1.0},
        {"type": "gust", "amplitude": -2.0, "length": 25, "axis": "v", "shape": "pulse"},
    ]},
    "turbulence": {"sigma": 1.0, "scale_length": 150},
}  # fmt: skip


@pytest.fixture(scope="module")
def gusty():
    scenario = Scenario.model_validate(GUSTY)
    return scenario, resolve_resources(scenario)


def test_the_signal_vector_holds_every_recorded_signal_once():
    columns = [c for group in RECORDED for _, c in group_columns(group)]
    places = [SIGNALS.slice(b) for b in ("engine_states", "engine_derivatives")]
    engine = [k for block in places for k in range(block.start, block.stop)]
    # the Beaver has no engine state: every other column once, those of an engine's own
    assert sorted(columns) == [k for k in range(SIGNALS.size) if k not in engine]
    f16 = [c for group in RECORDED for _, c in group_columns(group, load_aircraft("f16"))]
    assert sorted(set(f16)) == sorted(f16) and set(engine) <= set(f16)
    assert [s.name for s, _ in group_columns("states")] == [s.name for s in STATES]
    assert [s.name for s, _ in group_columns("inputs")] == [s.name for s in INPUTS]
    assert [s.name for s, _ in group_columns("outputs")] == [s.name for s in OUTPUTS]
    assert [s.name for s, _ in group_columns("wind")][-3:] == ["WN", "WE", "WD"]


def test_the_state_layout_names_every_state():
    layout = state_layout(gusts=2, turbulence=5, autopilot=3)
    names = state_names(layout, ("a", "b", "c"))
    assert len(names) == layout.size == 12 + 1 + 2 + 5 + 3
    assert names[GROUND] == "ground" and names[:12] == STATE_NAMES
    assert names[layout.offset("gusts")] == "gust0"
    assert names[layout.offset("turbulence")] == "turbulence0"
    assert names[layout.offset("autopilot") :] == ("ap_a", "ap_b", "ap_c")


def test_a_prepared_run_lays_out_its_components(gusty):
    run = PreparedRun(*gusty)
    assert run.layout["gusts"].size == 2
    assert run.config.gusts == 2 and run.config.turbulence == 1
    assert run.config.turbulence_offset == run.layout.offset("turbulence") == 15
    assert run.state.shape == (1, run.layout.size)
    assert run.groups == ["states", "inputs", "wind", "turbulence", "derivatives", "outputs"]
    assert run.state_names[13:15] == ("gust0", "gust1")


def test_the_run_derivative_is_the_aircraft_model_in_still_air():
    scenario = Scenario.model_validate(
        {"initial": {"trim": {"speed": 40, "altitude": 1000}}, "time": {"duration": 1}}
    )
    run = PreparedRun(scenario, resolve_resources(scenario))
    x0, u0 = run.members[0].x0, run.members[0].u0
    y = run.state[0].copy()
    y[1] += 0.02  # off the trim, so that the comparison is not of zeros
    ydot = run.derivative(0, 0.0, y)
    x = y[:12]
    assert ydot[:12] == pytest.approx(run.aircraft.derivatives(x, u0), rel=1e-13, abs=1e-13)
    # the ground distance flown grows at the ground speed
    assert ydot[GROUND] == pytest.approx(math.hypot(ydot[9], ydot[10]), rel=1e-15)
    assert np.allclose(run.derivative(0, 0.0, run.state[0])[:9], 0.0, atol=1e-9)
    assert x0[0] == pytest.approx(40.0)


def test_stepping_a_run_in_pieces_equals_one_run(gusty):
    whole = PreparedRun(*gusty)
    integrators.integrate_fixed(whole)
    pieces = PreparedRun(*gusty)
    integrators.start(pieces)
    for k_end in (1, 37, 38, 250, 400):
        integrators.advance(pieces, k_end)
        assert pieces.steps_done == k_end
    assert np.array_equal(pieces.state, whole.state)
    assert np.array_equal(pieces.records, whole.records, equal_nan=True)
    # the gust distance states grew at the airspeed once each gust started
    assert 0.0 < pieces.state[0, 13] < pieces.state[0, 14]


def test_the_stop_table_names_the_states_it_watches():
    from fdc_cli import load_aircraft

    envelope = load_aircraft("beaver").envelope
    conditions = guard_conditions(envelope)
    table = stop_table(conditions)
    watched = {STATE_NAMES[int(row[kernel.STOP_STATE])] for row in table}
    assert watched == {"V", "alpha", "beta", "theta", "H"}
    assert table[:, kernel.STOP_CODE].tolist() == list(range(2, 2 + len(conditions)))
    state = np.zeros(12)
    state[0], state[11] = 45.0, 100.0
    assert kernel.stop_reason(state, table) == 0
    state[0] = envelope.airspeed_guard[0] - 1.0  # too slow: the first row
    assert kernel.stop_reason(state, table) == 2
    state[0], state[7] = 45.0, math.radians(-86.0)  # |theta| past the Euler guard
    code = kernel.stop_reason(state, table)
    assert conditions[code - 2].state == "theta" and conditions[code - 2].guard
    state[7], state[3] = 0.0, np.nan
    assert kernel.stop_reason(state, table) == kernel.NOT_FINITE
