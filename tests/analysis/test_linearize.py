"""Linearisation against FDC's published Aac/Bac (spec 08 §8.2) and against itself."""

from __future__ import annotations

import numpy as np
import pytest

from fdc_cli.analysis import linearize
from fdc_cli.analysis.linearize import DEFAULT_OUTPUTS
from fdc_cli.errors import UsageError


@pytest.fixture(scope="module")
def lin(beaver, fdc_lin):
    return linearize(beaver, fdc_lin["x"], fdc_lin["u"])


def test_shapes_and_names(lin):
    assert lin.A.shape == (12, 12) and lin.B.shape == (12, 12)
    assert lin.C.shape == (16, 12) and lin.D.shape == (16, 12)
    assert lin.outputs == DEFAULT_OUTPUTS
    assert lin.inputs[:6] == ("deltae", "deltaa", "deltar", "deltaf", "n", "pz")
    assert lin.inputs[6:] == ("uw", "vw", "ww", "uwdot", "vwdot", "wwdot")


def test_A_matches_fdc_linmod(lin, fdc_lin):
    # FDC's linmod differencing noise is about 2e-4 (08 §8.2); the requirement is 5e-4
    assert np.max(np.abs(lin.A - fdc_lin["Aac"])) < 5e-4


def test_B_matches_fdc_relative(lin, fdc_lin):
    # relative to max(|Bac|, 1e-6·max|Bac|): entries that are zero in both stay comparable
    ref = fdc_lin["Bac"]
    floor = 1e-6 * np.max(np.abs(ref))
    rel = np.abs(lin.B - ref) / np.maximum(np.abs(ref), floor)
    assert np.max(rel) < 1e-5


def test_C_D_match_fdc(lin, fdc_lin):
    assert np.max(np.abs(lin.C - fdc_lin["Cac"])) < 1e-4
    assert np.max(np.abs(lin.D - fdc_lin["Dac"])) < 1e-8


def test_richardson_is_step_independent(beaver, fdc_lin, lin):
    coarse = linearize(beaver, fdc_lin["x"], fdc_lin["u"], step=1e-3)
    assert np.max(np.abs(coarse.A - lin.A)) < 1e-8
    assert np.max(np.abs(coarse.B - lin.B)) < 1e-8
    central = linearize(beaver, fdc_lin["x"], fdc_lin["u"], scheme="central")
    assert np.max(np.abs(central.A - lin.A)) < 1e-5  # O(h²) scheme: close but less accurate


def test_exact_kinematic_entries(lin, fdc_lin):
    theta, phi = fdc_lin["x"][7], fdc_lin["x"][8]
    s = lin.states.index
    assert lin.A[s("theta"), s("q")] == pytest.approx(np.cos(phi), abs=1e-10)
    assert lin.A[s("psi"), s("r")] == pytest.approx(np.cos(phi) / np.cos(theta), abs=1e-10)
    assert lin.A[s("phi"), s("p")] == pytest.approx(1.0, abs=1e-10)


def test_decoupled_subsets(lin):
    lon = lin.longitudinal()
    assert lon.states == ("V", "alpha", "q", "theta")
    assert lon.inputs == ("deltae", "deltaf", "n", "pz", "uw", "ww", "uwdot", "wwdot")
    assert lon.A.shape == (4, 4) and lon.B.shape == (4, 8)
    assert "Hdot" in lon.outputs and lon.C.shape == (len(lon.outputs), 4)
    lat = lin.lateral(with_heading=True)
    assert lat.states == ("beta", "p", "r", "phi", "psi")
    assert lat.inputs == ("deltaa", "deltar", "vw", "vwdot")
    s = lin.states.index
    assert lat.A[0, 1] == lin.A[s("beta"), s("p")]
    custom = lin.subset(["V", "H"], ["pz"], ["Hdot"])
    assert custom.A.shape == (2, 2) and custom.D.shape == (1, 1)
    with pytest.raises(UsageError):
        lin.subset(["V", "nope"])


def test_named_outputs(beaver, fdc_lin):
    lin = linearize(beaver, fdc_lin["x"], fdc_lin["u"], outputs=["Ay", "Vdot", "Vc"])
    assert lin.C.shape == (3, 12)
    assert np.allclose(lin.C[1], lin.A[0])  # Vdot output = the V row of A
    with pytest.raises(UsageError):
        linearize(beaver, fdc_lin["x"], fdc_lin["u"], outputs=["nonsense"])
