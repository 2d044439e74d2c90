"""LinearModel <-> python-control StateSpace: names, matrices, poles, frequency response."""

from __future__ import annotations

import numpy as np
import pytest

from fdc_cli.analysis import linearize
from fdc_cli.analysis.linearize import LinearModel
from fdc_cli.postprocessing.analysis_plots import frequency_response


@pytest.fixture(scope="module")
def lin(beaver, fdc_lin):
    return linearize(beaver, fdc_lin["x"], fdc_lin["u"]).longitudinal()


def test_named_signals_and_round_trip(lin):
    system = lin.to_statespace(name="beaver")
    assert system.state_labels == list(lin.states)
    assert system.input_labels == list(lin.inputs)
    assert system.output_labels == list(lin.outputs)
    assert system.isctime(strict=True) and system.name == "beaver"
    back = LinearModel.from_statespace(system, point=lin.point, info={"from": "control"})
    for name in ("A", "B", "C", "D"):
        assert np.array_equal(getattr(back, name), getattr(lin, name)), name
    assert (back.states, back.inputs, back.outputs) == (lin.states, lin.inputs, lin.outputs)
    assert back.point == lin.point and back.info == {"from": "control"}


def test_poles_and_frequency_response_match(lin):
    import control

    system = lin.to_statespace()
    poles = np.sort_complex(system.poles())
    assert np.allclose(poles, np.sort_complex(np.linalg.eigvals(lin.A)), rtol=1e-10, atol=1e-12)
    omega = np.logspace(-2, 1.5, 25)
    for source, target in (("deltae", "q"), ("deltae", "theta"), ("pz", "V")):
        sub = system[target, source]  # python-control indexes by signal name
        data = control.frequency_response(sub, omega)
        expected = frequency_response(lin, source, target, omega)
        assert np.asarray(data.complex).reshape(-1) == pytest.approx(expected, rel=1e-9)


def test_from_a_transfer_function_and_the_limits():
    import control

    model = LinearModel.from_statespace(control.tf([2.0], [1.0, 3.0]))
    assert model.A.shape == (1, 1) and model.A[0, 0] == pytest.approx(-3.0)
    assert (model.C @ np.linalg.solve(-model.A, model.B) + model.D)[0, 0] == pytest.approx(2 / 3)
    with pytest.raises(ValueError, match="continuous-time"):
        LinearModel.from_statespace(control.ss([[0.5]], [[1.0]], [[1.0]], [[0.0]], dt=0.1))
    empty = LinearModel(np.eye(2), np.zeros((2, 0)), np.zeros((0, 2)), np.zeros((0, 0)),
                        ("a", "b"), (), ())  # fmt: skip
    with pytest.raises(ValueError, match="at least one input and one output"):
        empty.to_statespace()
