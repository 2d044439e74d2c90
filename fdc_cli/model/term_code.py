"""An aircraft's term model written out as code of its own, compiled once per term table.

aerodynamics.coefficients sums the terms from their table: for each term an indirect load
of every factor (padded with 1.0 to the widest term), about 200 ns per evaluation for the
Beaver, more than half of the whole derivative. This module writes the same sums out for
one term table as straight-line Python and compiles it as a C-callable function the
compiled loop calls at its address (ModelArrays.code, an integer: the loop is compiled once
for every aircraft):

    code(variables, parameters, C) -> CY_betadot

`variables` are the term model's variables (aerodynamics.coefficients), `parameters` the
aircraft's parameter vector, whose term values are read from P_TERMS on: the values may
differ from aircraft to aircraft (a campaign varying a coefficient) with one compiled
function. It multiplies and adds what the table says in the table's order, leaving out
only the factors 1.0 that pad short terms (exact), so the coefficients are the same to the
bit (tests/model/test_term_code.py). The source is kept in the kernel cache, named by its
digest (model/_jit.generated_module).

Aircraft build their ModelArrays without code (`code` 0: the kernels sum the table);
`with_compiled_terms` gives the compiled one (compilation.prepare does, before a run). An
address, not the function object: numba types an integer argument fast, and a function
object slowly at every call from Python.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from . import _jit
from .aerodynamics import IMPLICIT, N_COEFFICIENTS, ONE

_HEADER = '''"""The term model of one term table, written by fdc_cli/model/term_code.py (its digest
names the file). Do not edit."""

from fdc_cli.model._jit import compiled_function
from fdc_cli.model.term_code import SIGNATURE

'''


def signature():
    """The function's numba signature: (variables, parameters, C) pointers -> CY_betadot."""
    from numba.core import types

    pointer = types.CPointer(types.float64)
    return types.float64(pointer, pointer, pointer)


SIGNATURE = signature() if _jit.JIT_ENABLED else None


def module_source(table: np.ndarray, values_at: int) -> str:
    """The generated module of the term table (aerodynamics.encode_terms), whose values are
    in the parameter vector from `values_at`."""
    lines = ["@compiled_function(SIGNATURE)", "def code(v, prm, C):"]
    lines += [f"    C[{k}] = 0.0" for k in range(N_COEFFICIENTS + 1)]
    current = None
    for k, row in enumerate(table):
        slot = int(row[0])
        if slot != current:
            if current is not None:
                lines.append(f"    C[{current}] += acc")
            current = slot
            lines.append("    acc = 0.0")
        term = f"prm[{values_at + k}]"
        for index in row[1:]:
            if int(index) != ONE:  # (x 1.0: exact)
                term = f"({term} * v[{int(index)}])"
        lines.append(f"    acc += {term}")
    if current is not None:
        lines.append(f"    C[{current}] += acc")
    lines.append(f"    return C[{IMPLICIT}]")
    return _HEADER + "\n".join(lines) + "\n"


def with_compiled_terms(model, values_at: int, announce: Callable[[], None] | None = None):
    """`model` (aircraft.ModelArrays) with its term model compiled (`code` set); the term
    values are read from the parameters at `values_at`. `announce` is called before a term
    table is compiled for the first time here (about a second; then cached)."""
    if not _jit.JIT_ENABLED or model.code:
        return model
    source = module_source(model.terms, values_at)
    if announce is not None and not _jit.generated_before(source):
        announce()
    return model._replace(code=_jit.generated_module(source).code.address)
