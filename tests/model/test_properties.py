"""Property-based tests over the validity envelope: finiteness, shapes, ensemble consistency."""

import os
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from fdc_cli.model.signals import OUTPUT_NAMES

from ..conftest import ROOT


def envelope_point():
    deg = np.pi / 180
    state = st.tuples(
        st.floats(30, 60),
        st.floats(-5 * deg, 15 * deg),
        st.floats(-10 * deg, 10 * deg),
        st.floats(-0.5, 0.5),
        st.floats(-0.5, 0.5),
        st.floats(-0.5, 0.5),
        st.floats(-np.pi, np.pi),
        st.floats(-30 * deg, 30 * deg),
        st.floats(-60 * deg, 60 * deg),
        st.floats(-1e4, 1e4),
        st.floats(-1e4, 1e4),
        st.floats(0, 5000),
    )
    inputs = st.tuples(
        st.floats(-25 * deg, 20 * deg),
        st.floats(-20 * deg, 20 * deg),
        st.floats(-25 * deg, 25 * deg),
        st.floats(0, 40 * deg),
        st.floats(1500, 2300),
        st.floats(10, 36.5),
    )
    wind = arrays(np.float64, 6, elements=st.floats(-10, 10))
    return st.tuples(state, inputs, wind)


@settings(max_examples=200, deadline=None)
@given(envelope_point())
def test_finite_everywhere_in_the_envelope(beaver, point):
    x, u, w = (np.asarray(v, dtype=float) for v in point)
    xdot = beaver.derivatives(x, u, w)
    out = beaver.outputs(x, u, w)
    assert xdot.shape == (12,)
    assert np.all(np.isfinite(xdot))
    assert set(out) == set(OUTPUT_NAMES)
    assert all(np.isfinite(v) for v in out.values())


@settings(max_examples=25, deadline=None)
@given(st.lists(envelope_point(), min_size=1, max_size=20))
def test_ensemble_equals_stacked_single_calls(beaver, points):
    X = np.array([p[0] for p in points], dtype=float)
    U = np.array([p[1] for p in points], dtype=float)
    W = np.array([p[2] for p in points], dtype=float)
    stacked = np.array([beaver.derivatives(x, u, w) for x, u, w in zip(X, U, W)])
    np.testing.assert_array_equal(beaver.derivatives(X, U, W), stacked)
    outputs = beaver.outputs(X, U, W)
    singles = [beaver.outputs(x, u, w) for x, u, w in zip(X, U, W)]
    for name in ("Vc", "Ay", "chi", "Cn"):
        assert outputs[name].shape == (len(points),)
        np.testing.assert_array_equal(outputs[name], [s[name] for s in singles])


def test_inputs_broadcast_over_an_ensemble(beaver):
    x = np.tile([45, 0.1, 0, 0, 0, 0, 0, 0.1, 0, 0, 0, 100.0], (4, 1))
    x[:, 0] = [40, 45, 50, 55]
    u = np.array([-0.03, 0, 0, 0, 1800, 22])
    xdot = beaver.derivatives(x, u)
    assert xdot.shape == (4, 12)
    np.testing.assert_array_equal(xdot[2], beaver.derivatives(x[2], u))


@pytest.mark.parametrize(
    ("x", "u"),
    [
        (np.zeros(11), np.zeros(6)),
        (np.zeros(12), np.zeros(5)),
        (np.zeros((2, 3, 12)), np.zeros(6)),
        (np.zeros((3, 12)), np.zeros((2, 6))),
    ],
)
def test_wrong_shapes_are_rejected_clearly(beaver, x, u):
    with pytest.raises(ValueError, match="expected states"):
        beaver.derivatives(x, u)


def test_interpreted_path_equals_compiled_path(beaver):
    # FDC_DISABLE_JIT=1 runs the same physics as plain Python (the debugging path)
    script = (
        "import numpy as np, json\n"
        "from fdc_cli import load_aircraft\n"
        "ac = load_aircraft('beaver')\n"
        "x = np.array([42.0, 0.09, 0.05, 0.12, -0.07, 0.09, 0.6, 0.15, -0.3, 120, -40, 800])\n"
        "u = np.array([-0.05, 0.03, -0.02, 0.1, 1900.0, 24.0])\n"
        "print(json.dumps([ac.derivatives(x, u).tolist(), ac.outputs(x, u)]))\n"
    )
    env = dict(os.environ, FDC_DISABLE_JIT="1")
    result = subprocess.run(
        [sys.executable, "-c", script],
        env=env,
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    import json

    xdot, out = json.loads(result.stdout)
    x = np.array([42.0, 0.09, 0.05, 0.12, -0.07, 0.09, 0.6, 0.15, -0.3, 120.0, -40.0, 800.0])
    u = np.array([-0.05, 0.03, -0.02, 0.1, 1900.0, 24.0])
    np.testing.assert_allclose(xdot, beaver.derivatives(x, u), rtol=1e-13, atol=1e-15)
    compiled = beaver.outputs(x, u)
    for name, value in out.items():
        assert value == pytest.approx(compiled[name], rel=1e-13, abs=1e-15)
