"""Notebook display of trim results and linear models; LinearModel <-> python-control."""

from __future__ import annotations

import numpy as np
import pytest

from fdc_cli.analysis.display import table
from fdc_cli.analysis.linearize import LinearModel
from fdc_cli.analysis.trim import trim
from fdc_cli.analysis.trim_condition import TrimCondition


def test_table_escapes_text():
    page = table("a & b", ("<x>",), [("<script>",), (1.23456789,)])
    assert "<caption>a &amp; b</caption>" in page
    assert "<th>&lt;x&gt;</th>" in page and "<td>&lt;script&gt;</td>" in page
    assert "<td>1.23457</td>" in page


def test_trim_html_lists_state_and_inputs_with_units(beaver):
    result = trim(beaver, TrimCondition(speed=45.0, altitude=609.6))
    page = result._repr_html_()
    assert "Trim (root): converged" in page
    assert "<td>state</td><td>V</td><td>45</td><td>m/s</td>" in page
    assert "<td>input</td><td>n</td>" in page and "<td>rpm</td>" in page
    assert page.count("<tr>") == 1 + 12 + 6 + len(result.warnings)


def test_linear_model_html_shows_names_and_eigenvalues():
    A = np.array([[-1.0, 2.0], [-2.0, -1.0]])  # eigenvalues -1 ± 2j
    model = LinearModel(A, np.eye(2), np.eye(2), np.zeros((2, 2)),
                        ("a", "b"), ("u<1>", "u2"), ("a", "b"))  # fmt: skip
    page = model._repr_html_()
    assert "LinearModel: 2 states, 2 inputs, 2 outputs" in page
    assert "u&lt;1&gt;, u2" in page
    assert "-1+2j" in page and "-1-2j" in page


def test_to_control_and_from_control_keep_the_names():
    control = pytest.importorskip("control")
    A = np.array([[0.0, 1.0], [-4.0, -0.4]])
    model = LinearModel(A, np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]]), np.zeros((1, 1)),
                        ("theta", "q"), ("deltae",), ("theta",))  # fmt: skip
    sys = model.to_control("pitch")
    assert isinstance(sys, control.StateSpace)
    assert sys.state_labels == ["theta", "q"] and sys.input_labels == ["deltae"]
    assert sys.output_labels == ["theta"] and sys.name == "pitch"
    # the DC gain of 1/(s² + 0.4 s + 4): 0.25
    assert control.dcgain(sys) == pytest.approx(0.25)
    back = LinearModel.from_control(sys, point={"theta": 0.1})
    assert back.states == ("theta", "q") and back.outputs == ("theta",)
    np.testing.assert_array_equal(back.A, A)
    assert back.point == {"theta": 0.1}
