"""Force and moment coefficients as generic sums of terms.

Every coefficient (aerodynamic CX ... Cn and propulsive CXp ... Cnp) is a sum of terms, each a
constant times a product of integer powers of the model variables below. An aircraft is then a
data file, not code: FDC's Beaver (LR-556) is one set of terms.

A term is encoded for the kernel as one row of an integer table: the index of the coefficient
it adds to, the number of factors, then (variable index, power) for each factor.
"""

from __future__ import annotations

import numpy as np

from ._jit import kernel

#: Model variables a term may contain (all dimensionless or in rad).
VARIABLES = {
    "alpha": "angle of attack [rad]",
    "beta": "sideslip angle [rad]",
    "pb2V": "dimensionless roll rate p b / 2V",
    "qc_V": "dimensionless pitch rate q cbar / V (full chord, FDC's convention)",
    "rb2V": "dimensionless yaw rate r b / 2V",
    "deltae": "elevator deflection [rad]",
    "deltaa": "aileron deflection [rad]",
    "deltar": "rudder deflection [rad]",
    "deltaf": "flap deflection [rad]",
    "dpt": "dimensionless total-pressure increase across the propeller",
    "betadot_b2V": "dimensionless sideslip rate betadot b / 2V (CY only, first power)",
}
VARIABLE_NAMES = tuple(VARIABLES)
N_VARIABLES = len(VARIABLE_NAMES)
BETADOT = VARIABLE_NAMES.index("betadot_b2V")

#: Coefficients a term may add to, in kernel order.
COEFFICIENT_NAMES = ("CX", "CY", "CZ", "Cl", "Cm", "Cn", "CXp", "CYp", "CZp", "Clp", "Cmp", "Cnp")
N_COEFFICIENTS = len(COEFFICIENT_NAMES)
CY = COEFFICIENT_NAMES.index("CY")
#: Distinct variables a single term may multiply.
MAX_FACTORS = 6
TABLE_WIDTH = 2 + 2 * MAX_FACTORS


def encode_terms(terms: list[tuple[str, float, dict[str, int]]]) -> tuple[np.ndarray, np.ndarray]:
    """Turn (coefficient name, value, {variable: power}) triples into kernel arrays.

    Returns (values (n,), table (n, TABLE_WIDTH) of int64).
    """
    values = np.zeros(len(terms))
    table = np.zeros((len(terms), TABLE_WIDTH), dtype=np.int64)
    for k, (target, value, powers) in enumerate(terms):
        factors = [(VARIABLE_NAMES.index(name), p) for name, p in powers.items() if p]
        if powers.get("betadot_b2V", 0) and (target != "CY" or powers["betadot_b2V"] != 1):
            raise ValueError("betadot_b2V may appear only in CY terms, to the first power")
        if len(factors) > MAX_FACTORS:
            raise ValueError(f"a term may multiply at most {MAX_FACTORS} variables")
        values[k] = value
        table[k, 0] = COEFFICIENT_NAMES.index(target)
        table[k, 1] = len(factors)
        for f, (index, power) in enumerate(factors):
            table[k, 2 + 2 * f] = index
            table[k, 3 + 2 * f] = power
    return values, table


@kernel
def coefficients(variables, values, table, C):
    """Sum the terms into C (N_COEFFICIENTS,); return CY_betadot.

    variables: (N_VARIABLES,) in VARIABLE_NAMES order. Terms containing betadot_b2V are not
    added to C: their sum without the betadot_b2V factor is returned, so that the equations of
    motion can solve the implicit sideslip-rate equation (spec 02 §2.4).
    """
    for i in range(N_COEFFICIENTS):
        C[i] = 0.0
    cy_betadot = 0.0
    for k in range(table.shape[0]):
        term = values[k]
        implicit = False
        for f in range(table[k, 1]):
            j = table[k, 2 + 2 * f]
            if j == BETADOT:
                implicit = True
                continue
            power = table[k, 3 + 2 * f]
            x = variables[j]
            term *= x if power == 1 else x**power
        if implicit:
            cy_betadot += term
        else:
            C[table[k, 0]] += term
    return cy_betadot
