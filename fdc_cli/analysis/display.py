"""Compact HTML tables for notebook display (`_repr_html_`) of trim results and linear models.

Every piece of text is escaped (html.escape); numbers are shown with 6 significant digits.
`table` is also used by the display of simulation results.
"""

from __future__ import annotations

import html
from collections.abc import Iterable, Sequence

import numpy as np

from ..model.signals import BY_NAME, JET_ENGINE_INPUTS, JET_ENGINE_STATES

_UNITS = {s.name: s.units for s in (*BY_NAME.values(), *JET_ENGINE_INPUTS, *JET_ENGINE_STATES)}

MAX_NAMES = 12  # names listed in one cell before "… and k more"


def cell(value: object) -> str:
    """A value as escaped text: floats to 6 significant digits."""
    if isinstance(value, (float, np.floating)):
        return html.escape(f"{float(value):.6g}")
    return html.escape(str(value))


def names(items: Sequence[str], limit: int = MAX_NAMES) -> str:
    """A comma-separated list of names, cut after `limit` with the count of the rest."""
    shown = ", ".join(items[:limit])
    rest = len(items) - limit
    return shown + (f", … and {rest} more" if rest > 0 else "")


def table(caption: str, header: Sequence[str], rows: Iterable[Sequence[object]]) -> str:
    """An HTML table with a caption, a header row and rows of escaped cells."""
    head = "".join(f"<th>{cell(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{cell(v)}</td>" for v in row) + "</tr>" for row in rows)
    return (
        f"<table><caption>{cell(caption)}</caption><thead><tr>{head}</tr></thead>"
        f"<tbody>{body}</tbody></table>"
    )


def _units(name: str) -> str:
    return _UNITS.get(name, "")


def trim_html(result) -> str:
    """A trim result (analysis.trim.TrimResult): status, then state and inputs with units."""
    status = "converged" if result.converged else "not converged"
    caption = f"Trim ({result.method}): {status}, residual norm {result.residual_norm:.3g}"
    rows = [("state", n, float(v), _units(n)) for n, v in result.state.items()]
    rows += [("input", n, float(v), _units(n)) for n, v in result.inputs.items()]
    rows += [("warning", "", w, "") for w in result.warnings]
    return table(caption, ("", "name", "value", "units"), rows)


def linear_html(model) -> str:
    """A linear model (analysis.linearize.LinearModel): its signals and the eigenvalues of A."""
    caption = (
        f"LinearModel: {len(model.states)} states, {len(model.inputs)} inputs, "
        f"{len(model.outputs)} outputs"
    )
    rows: list[Sequence[object]] = [
        ("states", names(model.states)),
        ("inputs", names(model.inputs)),
        ("outputs", names(model.outputs)),
    ]
    A = np.asarray(model.A, dtype=float)
    if A.size:
        eigenvalues = np.linalg.eigvals(A)
        eigenvalues = eigenvalues[np.argsort(-np.abs(eigenvalues))]
        shown = [f"{z.real:.4g}{z.imag:+.4g}j" if z.imag else f"{z.real:.4g}" for z in eigenvalues]
        rows.append(("eigenvalues of A [1/s]", names(shown)))
    return table(caption, ("", ""), rows)


__all__ = ["cell", "linear_html", "names", "table", "trim_html"]
