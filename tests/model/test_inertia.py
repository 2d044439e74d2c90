"""Inertia coefficients: spec 01 §1.1's GM2 table and their defining properties."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fdc_cli.model.inertia import inertia_coefficients, inertia_tensor

# spec 01 §1.1 (rows pdot, qdot, rdot; columns L M N p² pq pr q² qr r²)
GM2_TABLE = np.array([
    [1.863186e-4, 0, 1.964245e-6, 0, 1.885324e-2, 0, 0, -7.883253e-1, 0],
    [0, 1.443224e-4, 0, -1.697809e-2, 0, 8.356788e-1, 0, 0, 1.697809e-2],
    [1.964245e-6, 0, 8.963648e-5, 0, -1.396502e-1, 0, 0, -1.885324e-2, 0],
])  # fmt: skip

BEAVER = dict(Ix=5368.39, Iy=6928.93, Iz=11158.75, Jxy=0.0, Jxz=117.64, Jyz=0.0)


def test_beaver_gm2_table():
    gm2 = inertia_coefficients(inertia_tensor(**BEAVER))
    # the table has 7 significant digits
    np.testing.assert_allclose(gm2, GM2_TABLE, rtol=5e-7, atol=1e-12)


def test_beaver_model_uses_the_computed_coefficients(beaver):
    np.testing.assert_allclose(beaver.gm2, GM2_TABLE, rtol=5e-7, atol=1e-12)


inertias = st.floats(100.0, 20000.0)
products = st.floats(-50.0, 50.0)


@given(
    inertias,
    inertias,
    inertias,
    products,
    products,
    products,
    st.lists(st.floats(-3, 3), min_size=3, max_size=3),
)
def test_coefficients_solve_eulers_equation(Ix, Iy, Iz, Jxy, Jxz, Jyz, omega):
    I = inertia_tensor(Ix + 1000, Iy + 1000, Iz + 1000, Jxy, Jxz, Jyz)
    gm2 = inertia_coefficients(I)
    # the moment columns invert the tensor
    np.testing.assert_allclose(gm2[:, :3] @ I, np.eye(3), atol=1e-10)
    # the rate-product columns give -I^-1 (omega x I omega)
    p, q, r = omega
    products_ = np.array([p * p, p * q, p * r, q * q, q * r, r * r])
    expected = -np.linalg.solve(I, np.cross(omega, I @ np.array(omega)))
    np.testing.assert_allclose(gm2[:, 3:] @ products_, expected, atol=1e-12)


def test_tensor_sign_convention():
    I = inertia_tensor(1.0, 2.0, 3.0, 0.1, 0.2, 0.3)
    assert I[0, 1] == I[1, 0] == pytest.approx(-0.1)
    assert I[0, 2] == pytest.approx(-0.2)
    assert I[1, 2] == pytest.approx(-0.3)
