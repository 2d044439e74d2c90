"""The model against FDC's own function evaluations: every .tri file's xdot0 (spec 08 §8.1)."""

import numpy as np
import pytest

from fdc_cli.formats.fdc_files import read_fdc_trim

from ..conftest import TRI_FILES, relative_error


@pytest.mark.parametrize("path", TRI_FILES, ids=[p.name for p in TRI_FILES])
def test_single_state_reproduces_fdc_xdot0(beaver, path):
    trim = read_fdc_trim(path)
    xdot = beaver.derivatives(trim.x, trim.u)
    assert xdot.shape == (12,)
    assert relative_error(xdot, trim.xdot).max() <= 1e-9


def test_ensemble_reproduces_every_fdc_xdot0(beaver):
    trims = [read_fdc_trim(p) for p in TRI_FILES]
    X = np.array([t.x for t in trims])
    U = np.array([t.u for t in trims])
    reference = np.array([t.xdot for t in trims])
    xdot = beaver.derivatives(X, U)
    assert xdot.shape == (len(TRI_FILES), 12)
    assert relative_error(xdot, reference).max() <= 1e-9


def test_test_tri_values_printed_in_the_spec(beaver):
    # spec 08 §8.1, independent of the MAT file's exact bits
    x = [45, 0.1220298, -0.02730423, 0, 0, 0, 0, 0.09956882, 0, 0, 0, 0]
    u = [-0.01973138, 0.01749652, -0.04239311, 0, 1800, 20]
    xdot = beaver.derivatives(x, u)
    expected = [
        0.0002337785,
        -0.0002358983,
        0.002946427,
        -2.562178e-06,
        6.281632e-06,
        0.0002000901,
        0,
        0,
        0,
        44.97188,
        -1.228538,
        -1.010281,
    ]
    # the printed state has 7 digits; derivatives agree to that rounding
    np.testing.assert_allclose(xdot, expected, rtol=2e-4, atol=2e-6)
