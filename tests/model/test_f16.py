"""The F-16 of Stevens & Lewis (aircraft/f16.yaml): the book's check case, the data's sources,
the engine and the air-data fit, against the book's printed numbers and hand calculations.

Sources of the tables, compared entry by entry (1 098 numbers of the aerodynamic and damping
tables, 108 of the thrust tables): AlexS12/FlightMechanicsSimulator.jl
lib/f16_fortran/src/f16_aero.f (A) and gyzhangqm/F16-simulation f16_deq.f (B); the thrust
tables of B also against olwyk/FYP2019 f16_engine.m. The comparison found:

    table  entry (alpha, beta)      A        B        A's comment lines
    Cl     (15..25, 5..30 deg)      18 entries differ, e.g. (25, 10): -0.037 / -0.040
    dLdr   (30, -10)                -0.002   0.000
    dNda   (35, -20)                0.015    0.016
    CYp    (45)                     -0.227   -0.227   -2.27
    Cmq    (-5)                     -5.40    -5.40    -0.540
    thrust (idle, military, max)    all 108 agree (B and olwyk)

The file takes A's values: with them the check case reproduces (below); the CYp and Cmq
values of A's comments are tenfold outliers, and the check case reads neither entry.
"""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from fdc_cli.formats.aircraft_file import AircraftFile
from fdc_cli.model.aircraft import ModelArrays
from fdc_cli.model.atmosphere import stevens_lewis_atmosphere
from fdc_cli.model.equations_of_motion import P_GM2
from fdc_cli.model.thrust_equations import derivatives_many
from fdc_cli.units import DEG, FT, LBF, SLUG

F16_YAML = Path(__file__).resolve().parents[2] / "aircraft" / "f16.yaml"
DATA = yaml.safe_load(F16_YAML.read_text())

# The book's check case (section 3.6): xcg = 0.4; its state and inputs, in its units and order
# [Vt ft/s, alpha, beta, phi, theta, psi rad, P, Q, R rad/s, north, east, h ft, pow %] and
# [throttle, elevator, aileron, rudder deg], and the state derivative it prints.
BOOK_X = [500.0, 0.5, -0.2, -1.0, 1.0, -1.0, 0.7, -0.8, 0.9, 1000.0, 900.0, 10000.0, 90.0]
BOOK_U = [0.9, 20.0, -15.0, -20.0]
BOOK_XDOT = [-75.23724, -0.8813491, -0.4759990, 2.505734, 0.3250820, 2.145926, 12.62679,
             0.9649671, 0.5809759, 342.4439, -266.7707, 248.1241, -58.68999]  # fmt: skip
RATES = (6, 7, 8)  # Pdot, Qdot, Rdot in the book's order
# the book's rounded inertia constants of its rate equations (ft, slug)
BOOK_C = (-0.770, 0.02755, 1.055e-4, 1.642e-6, 0.9604, 1.759e-2, 1.792e-5, -0.7336, 1.587e-5)


def model(data=DATA, xcg=0.4):
    data = copy.deepcopy(data)
    data["mass_properties"]["xcg"] = xcg
    return AircraftFile.model_validate(data).to_model()


def fdc_state_and_inputs():
    """The check case in fdc's SI state order [V a b p q r psi theta phi xe ye H pow]."""
    vt, a, b, phi, theta, psi, p, q, r, north, east, h, power = BOOK_X
    x = [vt * FT, a, b, p, q, r, psi, theta, phi, north * FT, east * FT, h * FT, power]
    thtl, el, ail, rdr = BOOK_U
    return np.array(x), np.array([el * DEG, ail * DEG, rdr * DEG, 0.0, thtl])


def book_order(xdot):
    """fdc's derivative in the book's order and units."""
    return np.array([
        xdot[0] / FT, xdot[1], xdot[2], xdot[8], xdot[7], xdot[6], xdot[3], xdot[4], xdot[5],
        xdot[9] / FT, xdot[10] / FT, xdot[11] / FT, xdot[12],
    ])  # fmt: skip


def derivative(aircraft, arrays=None):
    x, u = fdc_state_and_inputs()
    X, U, W = x[None, :], u[None, :], np.zeros((1, 6))
    return book_order(derivatives_many(X, U, W, *(arrays or aircraft.arrays))[0])


def book_inertia_coefficients() -> np.ndarray:
    """GM2 ([pdot, qdot, rdot] = GM2 [L, M, N, p², pq, pr, q², qr, r²], SI) of the book's
    c1 … c9: pdot = (c1 r + c2 p) q + c3 L + c4 N, qdot = c5 p r - c6 (p² - r²) + c7 M,
    rdot = (c8 p - c2 r) q + c4 L + c9 N (the engine's gyroscopic moments are in L, M, N)."""
    c1, c2, c3, c4, c5, c6, c7, c8, c9 = BOOK_C
    per_inertia = 1.0 / (SLUG * FT * FT)  # c3, c4, c7, c9 are per slug ft²
    c3, c4, c7, c9 = (c * per_inertia for c in (c3, c4, c7, c9))
    return np.array([
        [c3, 0.0, c4, 0.0, c2, 0.0, 0.0, c1, 0.0],
        [0.0, c7, 0.0, -c6, 0.0, c5, 0.0, 0.0, c6],
        [c4, 0.0, c9, 0.0, c8, 0.0, 0.0, -c2, 0.0],
    ])  # fmt: skip


def test_check_case_every_derivative_but_the_rates_to_the_printed_digits():
    xdot = derivative(model())
    others = [k for k in range(13) if k not in RATES]
    assert xdot[others] == pytest.approx(np.array(BOOK_XDOT)[others], rel=1e-6)
    # with the exact inertia the rates differ from the book's in the fourth or fifth digit
    assert xdot[list(RATES)] == pytest.approx(np.array(BOOK_XDOT)[list(RATES)], rel=3e-4)


def test_check_case_rates_with_the_books_rounded_inertia_constants():
    aircraft = model()
    prm = aircraft.arrays.parameters.copy()
    prm[P_GM2 : P_GM2 + 27] = book_inertia_coefficients().ravel()
    xdot = derivative(aircraft, ModelArrays(prm, *aircraft.arrays[1:]))
    assert xdot == pytest.approx(np.array(BOOK_XDOT), rel=1e-6)


def test_the_exact_inertia_rounds_to_the_books_constants():
    """The model keeps the exact inertia; its coefficients are the book's c1 … c9 to the
    digits printed (so the rate differences above are the book's rounding)."""
    per_inertia = SLUG * FT * FT  # the moment columns in the book's units, per slug ft²
    exact, book = model().gm2, book_inertia_coefficients()
    for (i, j), c in np.ndenumerate(book):
        if c:
            scale = per_inertia if j < 3 else 1.0
            digits = 3 if (i, j) == (0, 7) else 4  # c1 = -0.770 has three
            rounded = float(f"{exact[i, j] * scale:.{digits}g}")
            assert rounded == pytest.approx(c * scale, rel=1e-12)


def with_entries(changes):
    """The file's data with table entries changed: (coefficient, term, row, column, value)."""
    data = copy.deepcopy(DATA)
    for coefficient, term, row, column, number in changes:
        values = data["aerodynamics"][coefficient][term]["table"]["values"]
        if row is None:
            values[column] = number
        else:
            values[row][column] = number
    return data


def test_the_check_case_decides_between_the_sources():
    """B's Cl and dLdr entries (where they differ from A's, the file's) miss the book's pdot
    and rdot by far more than the inertia rounding."""
    b_values = {  # (|beta| row, alpha column): B's Cl, at alpha = 15, 20, 25 deg
        1: (-0.022, -0.022, -0.021), 2: (-0.041, -0.045, -0.040), 3: (-0.054, -0.057, -0.054),
        4: (-0.060, -0.069, -0.067), 5: (-0.063, -0.081, -0.079), 6: (-0.068, -0.089, -0.088),
    }  # fmt: skip
    changes = [("Cl", "Cl_table", row, 5 + k, v) for row, vs in b_values.items()
               for k, v in enumerate(vs)]  # fmt: skip
    changes.append(("Cl", "Cldr", 2, 8, 0.0))  # beta -10, alpha 30
    xdot = derivative(model(with_entries(changes)))
    assert abs(xdot[6] / BOOK_XDOT[6] - 1) > 1e-3
    assert abs(xdot[8] / BOOK_XDOT[8] - 1) > 5e-4


def test_the_corrected_damping_entries_do_not_enter_the_check_case():
    book = with_entries([("CY", "CYp", None, 11, -2.27), ("Cm", "Cmq", None, 1, -0.540)])
    assert np.array_equal(derivative(model(book)), derivative(model()))


def test_the_files_decided_entries():
    aero = DATA["aerodynamics"]
    assert aero["Cl"]["Cl_table"]["table"]["values"][2][7] == -0.037  # |beta| 10, alpha 25
    assert aero["Cl"]["Cldr"]["table"]["values"][2][8] == -0.002  # beta -10, alpha 30
    assert aero["Cn"]["Cnda"]["table"]["values"][1][9] == 0.015  # beta -20, alpha 35
    assert aero["CY"]["CYp"]["table"]["values"][11] == -0.227  # alpha 45
    assert aero["Cm"]["Cmq"]["table"]["values"][1] == -5.40  # alpha -5


def test_the_air_data_fit_by_hand():
    """At 10 000 ft: T = 519 (1 - 0.0703) °R, rho = 2.377e-3 (0.9297)^4.14 slug/ft³,
    a = sqrt(1.4 * 1716.3 T) ft/s; above 35 000 ft T = 390 °R."""
    g, T, ps, rho, _, a = stevens_lewis_atmosphere(10000.0 * FT)
    assert T * 1.8 == pytest.approx(519.0 * 0.9297, rel=1e-12)
    assert rho / (SLUG / FT**3) == pytest.approx(2.377e-3 * 0.9297**4.14, rel=1e-12)
    assert a / FT == pytest.approx(math.sqrt(1.4 * 1716.3 * 519.0 * 0.9297), rel=1e-12)
    assert g / FT == pytest.approx(32.17, rel=1e-12)
    assert ps / (LBF / FT**2) == pytest.approx(1715.0 * 2.377e-3 * 0.9297**5.14 * 519.0)
    assert stevens_lewis_atmosphere(40000.0 * FT)[1] * 1.8 == pytest.approx(390.0)


def test_engine_power_lag_and_thrust_by_hand():
    """pow 90 % at full military-and-above throttle 0.9: commanded 217.38 * 0.9 - 117.38,
    rate 5 1/s; at pow 30 % and throttle 0.3 (19.482 %, 10.518 below): rate 1 1/s; the thrust
    at sea level, Mach 0 and pow 50 % is military's 12 680 lbf."""
    aircraft = model()
    x, u = fdc_state_and_inputs()
    xdot = derivative(aircraft)
    assert xdot[12] == pytest.approx(5.0 * (217.38 * 0.9 - 117.38 - 90.0), rel=1e-12)
    x[12], u[4] = 30.0, 0.3
    slow = derivatives_many(x[None], u[None], np.zeros((1, 6)), *aircraft.arrays)[0]
    assert slow[12] == pytest.approx(64.94 * 0.3 - 30.0, rel=1e-12)
    # thrust: level, at rest in the air frame (V tiny, no aerodynamic force to speak of)
    level = np.zeros(13)
    level[0], level[12] = 1e-3, 50.0
    still = derivatives_many(level[None], np.zeros((1, 5)), np.zeros((1, 6)), *aircraft.arrays)
    mass = aircraft.mass
    assert still[0, 0] * mass == pytest.approx(12680.0 * LBF, rel=1e-6)
