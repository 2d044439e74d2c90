"""The jet aircraft's state equations compiled as a function of their own
(thrust_equations.compiled_equations), called at their address as the simulation loop calls
them: the same bits as `evaluate` called directly. And the model's Python entry points hand
the kernels writable arrays, so that read-only inputs compile nothing more."""

from __future__ import annotations

import numpy as np
import pytest

from fdc_cli import load_aircraft
from fdc_cli.model import equations_of_motion as eom
from fdc_cli.model import thrust_equations as jet
from fdc_cli.model._jit import JIT_ENABLED
from fdc_cli.model.term_code import with_compiled_terms

pytestmark = pytest.mark.skipif(not JIT_ENABLED, reason="compiled code only")


def _jet_states(n: int, seed: int = 7):
    """States, inputs and winds across and beyond the F-16's envelope (SI, rad, percent)."""
    rng = np.random.default_rng(seed)
    X = np.column_stack([
        rng.uniform(60.0, 300.0, n),  # V
        rng.uniform(-0.2, 0.8, n), rng.uniform(-0.3, 0.3, n),  # alpha, beta
        rng.uniform(-2.0, 2.0, (n, 3)),  # p, q, r
        rng.uniform(-3.0, 3.0, n), rng.uniform(-1.2, 1.2, n), rng.uniform(-3.0, 3.0, n),
        rng.uniform(-1e4, 1e4, (n, 2)), rng.uniform(0.0, 15000.0, n),  # xe, ye, H
        rng.uniform(0.0, 100.0, n),  # pow
    ])  # fmt: skip
    U = np.column_stack([rng.uniform(-0.45, 0.45, (n, 3)), np.zeros(n), rng.uniform(0, 1, n)])
    W = rng.uniform(-8.0, 8.0, (n, 6))
    return X, U, W


def _through_address():
    import numba

    @numba.njit
    def outputs(address, X, U, W, prm, terms, code, work, with_outputs):
        n = X.shape[0]
        Xdot = np.empty((n, jet.N_STATES))
        Y = np.empty((n, eom.N_OUTPUTS if with_outputs else 0))
        for i in range(n):
            jet.evaluate_at(address, X[i], U[i], W[i], prm, terms, code, Xdot[i],
                            jet.N_STATES - 1, Y[i], work)  # fmt: skip
        return Xdot, Y

    return outputs


@pytest.mark.parametrize("coded", [False, True], ids=["summed terms", "term code"])
def test_the_equations_at_their_address_give_the_same_bits(coded):
    f16 = load_aircraft("f16")
    model = f16.arrays
    if coded:
        model = with_compiled_terms(model, f16.term_values_at)
    X, U, W = _jet_states(400)
    direct_xdot, direct_y = jet.outputs_many(X, U, W, *model)
    work = np.empty(eom.work_size(model.parameters, model.terms))
    outputs = _through_address()
    address = jet.compiled_equations()
    assert address != 0
    xdot, y = outputs(address, X, U, W, *model, work, True)
    assert xdot.tobytes() == direct_xdot.tobytes()
    assert y.tobytes() == direct_y.tobytes()
    # without outputs (the loop's derivative): the state derivative alone, the same bits
    xdot_only, _ = outputs(address, X, U, W, *model, work, False)
    assert xdot_only.tobytes() == direct_xdot.tobytes()
    assert np.isfinite(direct_xdot).all()  # the states exercise the model, not NaN paths


def _mutable(dispatcher) -> bool:
    """Whether every array type the kernel was compiled for here is writable."""
    from numba.core import types

    return all(a.mutable for s in dispatcher.signatures for a in s if isinstance(a, types.Array))


def test_read_only_inputs_are_evaluated_without_compiling_again():
    beaver = load_aircraft("beaver")
    rng = np.random.default_rng(3)
    x = np.array([45.0, 0.05, 0.01, 0.0, 0.01, 0.0, 0.0, 0.05, 0.02, 0.0, 0.0, 600.0])
    u = np.array([-0.05, 0.0, 0.0, 0.0, 1800.0, 20.0])
    X = x + rng.normal(0.0, 0.01, (5, 12))
    expected_one, expected_many = beaver.derivatives(x, u), beaver.derivatives(X, u)
    for a in (x, u, X):
        a.setflags(write=False)
    assert beaver.derivatives(x, u).tobytes() == expected_one.tobytes()
    assert beaver.derivatives(X, u).tobytes() == expected_many.tobytes()  # broadcast u
    assert beaver.derivatives(x, u, np.broadcast_to(0.0, (6,))).tobytes() == expected_one.tobytes()
    # the kernels saw writable arrays only: one compiled version each, as for writable input
    assert _mutable(eom.derivatives_one) and _mutable(eom.derivatives_many)
