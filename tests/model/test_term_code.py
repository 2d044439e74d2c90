"""The term model compiled as code of its own (model/term_code.py) against the term table
summed by aerodynamics.coefficients: the same derivatives and outputs to the bit, for the
Beaver (a piston engine, no tables), the F-16 (gridded tables, a jet engine) and the test
aircraft, over states, inputs and winds spread across and beyond the envelope."""

from __future__ import annotations

import numpy as np
import pytest

from fdc_cli.formats.aircraft_file import load_aircraft
from fdc_cli.model import equations_of_motion as eom
from fdc_cli.model import thrust_equations as jet
from fdc_cli.model._jit import JIT_ENABLED
from fdc_cli.model.aerodynamics import ONE
from fdc_cli.model.term_code import module_source, with_compiled_terms

pytestmark = pytest.mark.skipif(not JIT_ENABLED, reason="compiled code only")


def spread(aircraft, n=400, seed=7):
    """n states, inputs and winds around and beyond the aircraft's trim range."""
    rng = np.random.default_rng(seed)
    n_x, n_u = len(aircraft.states), len(aircraft.inputs)
    X = rng.uniform(-0.6, 0.6, (n, n_x))
    X[:, 0] = rng.uniform(20.0, 250.0, n)  # V [m/s]
    X[:, 11] = rng.uniform(0.0, 9000.0, n)  # H [m]
    U = rng.uniform(-0.5, 0.5, (n, n_u))
    if n_x == jet.N_STATES:
        X[:, 12] = rng.uniform(0.0, 100.0, n)  # the power level [%]
        U[:, 4] = rng.uniform(0.0, 1.0, n)  # the throttle
    else:
        U[:, 4] = rng.uniform(1500.0, 2500.0, n)  # n [rpm]
        U[:, 5] = rng.uniform(15.0, 30.0, n)  # pz [inHg]
    W = rng.uniform(-5.0, 5.0, (n, 6))
    return X, U, W


@pytest.mark.parametrize("name", ["beaver", "f16", "testplane"])
def test_the_compiled_terms_give_the_table_sums_to_the_bit(name):
    aircraft = load_aircraft(name)
    X, U, W = spread(aircraft)
    module = jet if len(aircraft.states) == jet.N_STATES else eom
    summed = module.outputs_many(X, U, W, *aircraft.arrays)
    coded = with_compiled_terms(aircraft.arrays, aircraft.term_values_at)
    assert coded.coded == 1 and aircraft.arrays.coded == 0
    compiled = module.outputs_many(X, U, W, *coded)
    assert np.isfinite(summed[0]).all()
    for a, b in zip(summed, compiled):
        assert a.tobytes() == b.tobytes()


def test_the_source_has_a_product_per_term_without_its_padding():
    aircraft = load_aircraft("beaver")
    table = aircraft.arrays.terms
    source = module_source(table, aircraft.term_values_at)
    assert source.count("acc += ") == table.shape[0]
    assert f"v[{ONE}]" not in source  # the factors 1.0 that pad short terms are left out
    # one text per table (the values are read from the parameters): one compiled file
    assert module_source(table.copy(), aircraft.term_values_at) == source
