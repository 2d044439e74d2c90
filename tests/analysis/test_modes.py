"""Modal properties (06 §6.3) and mode names against the table of spec 08 §8.2."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fdc_cli.analysis import analyse, linearize, modes
from fdc_cli.analysis.modes import Mode

# 08 §8.2: modes of the published A, 4×4 blocks
TABLE = {
    "longitudinal": {
        "short period": (3.4505, 0.7068, 2.574, 0.284),
        "phugoid": (0.2566, 0.0642, 24.54, 42.08),
    },
    "lateral": {"Dutch roll": (1.1423, 0.4703, 6.233, 1.290)},
}
REAL = {"roll subsidence": (-5.79237, 0.120), "spiral": (-0.04924, 14.08)}
FULL = {
    "roll subsidence": -5.79172 + 0j,
    "short period": -2.43555 + 2.45279j,
    "Dutch roll": -0.54072 + 1.00428j,
    "spiral": -0.04675 + 0j,
    "phugoid": -0.01784 + 0.25799j,
    "altitude": 0.00024 + 0j,
}


@pytest.fixture(scope="module")
def lin(beaver, fdc_lin):
    return linearize(beaver, fdc_lin["x"], fdc_lin["u"])


@pytest.fixture(params=["ours", "fdc"])
def A_source(request, lin, fdc_lin):
    """The linear model from our Jacobian and from FDC's published Aac."""
    if request.param == "ours":
        return lin
    return type(lin)(
        fdc_lin["Aac"],
        fdc_lin["Bac"],
        fdc_lin["Cac"],
        fdc_lin["Dac"],
        lin.states,
        lin.inputs,
        lin.outputs,
    )


@pytest.mark.parametrize("subset", ["longitudinal", "lateral"])
def test_decoupled_modes_match_table(A_source, subset):
    model = A_source.decoupled(subset)
    found = {m.name: m for m in modes(model.A, model.states)}
    for name, (wn, zeta, period, t_half) in TABLE[subset].items():
        m = found[name]
        assert m.pair
        assert m.wn == pytest.approx(wn, rel=5e-3)
        assert m.zeta == pytest.approx(zeta, rel=5e-3)
        assert m.period == pytest.approx(period, rel=5e-3)
        assert m.t_half == pytest.approx(t_half, rel=5e-3)
    if subset == "lateral":
        for name, (lam, t_half) in REAL.items():
            assert found[name].eigenvalue.real == pytest.approx(lam, rel=5e-3)
            assert found[name].t_half == pytest.approx(t_half, rel=5e-3)
        assert set(found) == {"roll subsidence", "Dutch roll", "spiral"}
    else:
        assert set(found) == {"short period", "phugoid"}


def test_full_model_eigenvalues_and_names(A_source):
    analysis = analyse(A_source)
    found = {m.name: m.eigenvalue for m in analysis.modes}
    for name, lam in FULL.items():
        assert found[name].real == pytest.approx(lam.real, abs=2e-5), name
        assert found[name].imag == pytest.approx(lam.imag, abs=5e-5), name
    zeros = [m for m in analysis.modes if m.eigenvalue == 0]
    assert {m.name for m in zeros} == {"heading", "position north (xe)", "position east (ye)"}
    assert len(analysis.modes) == 9  # 3 pairs + 6 real modes = 12 eigenvalues
    assert len(analysis.eigenvalues) == 12


def test_ranks(lin):
    analysis = analyse(lin)
    assert analysis.controllability_rank == 12
    assert analysis.observability_rank == 12
    lon = analyse(lin.longitudinal())
    assert lon.controllability_rank == 4 and lon.observability_rank == 4
    # with no control input at all nothing is controllable
    empty = lin.subset(inputs=["uw"])
    assert analyse(empty, controls_only=True).controllability_rank == 0


def test_formulas_oscillatory():
    lam = complex(-0.5, 2.0)
    m = Mode("test", lam)
    wn = abs(lam)
    zeta = 0.5 / wn
    assert m.wn == pytest.approx(wn) and m.zeta == pytest.approx(zeta)
    assert m.wd == pytest.approx(2.0)
    assert m.period == pytest.approx(math.pi)
    assert m.peak_time == pytest.approx(math.pi / 2)
    assert m.tau == pytest.approx(2.0) and m.settling_time == pytest.approx(8.0)
    assert m.t_half == pytest.approx(math.log(2) / 0.5) and m.t_double is None
    # overshoot of a second-order system 100·exp(−πζ/√(1−ζ²)) (FDC 1.3 had it wrong)
    assert m.overshoot == pytest.approx(100 * math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2)))


def test_formulas_real_unstable():
    m = Mode("divergence", complex(0.1, 0.0))
    assert not m.pair and m.period is None and m.overshoot is None
    assert m.t_double == pytest.approx(math.log(2) / 0.1) and m.t_half is None
    assert m.to_dict()["eigenvalue"] == [0.1, 0.0]


def test_named_from_eigenvectors_not_order():
    # a longitudinal block with the states permuted: names must follow the states
    A = np.array(
        [
            [-0.04, 5.7, 0.0, -9.8],
            [-0.008, -1.46, 0.97, 0.0],
            [0.014, -7.1, -3.4, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ]
    )
    order = [3, 2, 1, 0]
    names = ["V", "alpha", "q", "theta"]
    P = np.ix_(order, order)
    found = {m.name for m in modes(A[P], [names[i] for i in order])}
    assert found == {"short period", "phugoid"}


def test_rank_counts_the_controllable_subspace_of_jordan_blocks():
    from fdc_cli.analysis.modes import _pbh_rank

    A = np.array([[0.0, 1.0], [0.0, 0.0]])  # a double integrator: one eigen-direction
    assert _pbh_rank(A, np.zeros((2, 1)), "h") == 0
    assert _pbh_rank(A, np.array([[0.0], [1.0]]), "h") == 2  # force on the velocity
    assert _pbh_rank(A, np.array([[1.0], [0.0]]), "h") == 1
    assert _pbh_rank(A, np.array([[1.0, 0.0]]), "v") == 2  # position measured
    assert _pbh_rank(A, np.array([[0.0, 1.0]]), "v") == 1
