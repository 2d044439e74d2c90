"""Inertia tensor and the inertia coefficients of the rotational equations."""

from __future__ import annotations

import numpy as np

#: Quadratic rate terms, in the column order of FDC's GM2 after [L, M, N].
RATE_PRODUCTS = ("p2", "pq", "pr", "q2", "qr", "r2")


def inertia_tensor(Ix: float, Iy: float, Iz: float, Jxy: float, Jxz: float, Jyz: float):
    """Body-axis inertia tensor [kg m^2], products of inertia with FDC's sign convention."""
    return np.array([[Ix, -Jxy, -Jxz], [-Jxy, Iy, -Jyz], [-Jxz, -Jyz, Iz]], dtype=float)


def inertia_coefficients(I: np.ndarray) -> np.ndarray:
    """The 3x9 matrix GM2 with [pdot, qdot, rdot] = GM2 @ [L, M, N, p², pq, pr, q², qr, r²].

    From Euler's equation I ω̇ = M − ω × (I ω): the first three columns are I⁻¹, the others are
    −I⁻¹ times the coefficients of each rate product in ω × (I ω) (seed report, table 2.2).
    """
    I_inv = np.linalg.inv(I)

    def gyro(omega):
        return np.cross(omega, I @ omega)

    e = np.eye(3)
    square = [gyro(e[i]) for i in range(3)]  # coefficients of p², q², r²

    def mixed(i, j):
        return gyro(e[i] + e[j]) - square[i] - square[j]

    columns = [square[0], mixed(0, 1), mixed(0, 2), square[1], mixed(1, 2), square[2]]
    quadratic = -I_inv @ np.column_stack(columns)
    return np.hstack([I_inv, quadratic])
