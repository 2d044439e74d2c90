"""Force and moment coefficients as generic sums of terms.

Every coefficient (aerodynamic CX ... Cn and propulsive CXp ... Cnp) is a sum of terms, each a
constant times a product of integer powers of the model variables below. An aircraft is then a
data file, not code: FDC's Beaver (LR-556) is one set of terms.

A term is encoded for the kernel as one row of an integer table: the index of the coefficient
it adds to (N_COEFFICIENTS for the implicit CY_betadot terms), then the variable index of each
factor, a variable repeated for a power (alpha**2: alpha, alpha), padded with the index ONE of
a constant 1.0. The rows are sorted by coefficient, so the kernel sums each coefficient in a
register: a fixed-width product per term, no branches on the factor count, and no
read-modify-write of C per term (which made every term wait for the previous one).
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
ONE = N_VARIABLES  # the variable slot after the model variables holds 1.0 (padding)
IMPLICIT = N_COEFFICIENTS  # coefficient slot of the implicit CY_betadot terms
TABLE_SLOTS = ONE + 1  # the variable slots after ONE hold the values of the tables, in order


def encode_terms(terms: list[tuple]) -> tuple[np.ndarray, np.ndarray]:
    """Turn (coefficient name, value, {variable: power}[, table number]) into kernel arrays.

    Returns (values (n,), table (n, 1 + degree) of int64), in the kernel's order: sorted by
    coefficient, the implicit CY_betadot terms last. Powers are non-negative integers. A term
    with a table number k (tables.py) has the factor of slot TABLE_SLOTS + k: the value of
    the aircraft's k-th table, which the equations of motion put there.
    """
    rows = []
    for target, value, powers, *tabulated in terms:
        factors = {name: p for name, p in powers.items() if p}
        if factors.get("betadot_b2V", 0) and (target != "CY" or factors["betadot_b2V"] != 1):
            raise ValueError("betadot_b2V may appear only in CY terms, to the first power")
        if len(factors) > MAX_FACTORS:
            raise ValueError(f"a term may multiply at most {MAX_FACTORS} variables")
        if any(not isinstance(p, (int, np.integer)) or p < 0 for p in factors.values()):
            raise ValueError("powers must be non-negative integers")
        slot = IMPLICIT if "betadot_b2V" in factors else COEFFICIENT_NAMES.index(target)
        indices = [VARIABLE_NAMES.index(name) for name, p in factors.items()
                   if name != "betadot_b2V" for _ in range(p)]  # fmt: skip
        if tabulated and tabulated[0] is not None:
            indices.insert(0, TABLE_SLOTS + tabulated[0])
        rows.append((slot, value, indices))
    rows.sort(key=lambda row: row[0])  # stable: the file's order within a coefficient
    degree = max([1] + [len(indices) for _, _, indices in rows])
    values = np.array([value for _, value, _ in rows], dtype=float)
    table = np.full((len(rows), 1 + degree), ONE, dtype=np.int64)
    for k, (slot, _, indices) in enumerate(rows):
        table[k, 0] = slot
        table[k, 1 : 1 + len(indices)] = indices
    return values, table


@kernel
def coefficients(variables, values, table, C):
    """Sum the terms into C (N_COEFFICIENTS + 1,); return CY_betadot (also in C[IMPLICIT]).

    variables: (N_VARIABLES + 1 + n_tables,) in VARIABLE_NAMES order, then 1.0 (slot ONE),
    then the tables' values (TABLE_SLOTS); the betadot_b2V slot is not read.
    Terms containing betadot_b2V are not added to CY: their sum
    without the betadot_b2V factor is returned, so that the equations of motion can solve the
    implicit sideslip-rate equation (spec 02 §2.4).
    """
    for i in range(N_COEFFICIENTS + 1):
        C[i] = 0.0
    n, width = table.shape
    if n == 0:
        return 0.0
    current = table[0, 0]
    acc = 0.0
    for k in range(n):
        term = values[k]
        for f in range(1, width):
            term *= variables[table[k, f]]
        if table[k, 0] != current:
            C[current] += acc
            current = table[k, 0]
            acc = 0.0
        acc += term
    C[current] += acc
    return C[IMPLICIT]
