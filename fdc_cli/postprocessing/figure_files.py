"""Writing figures: PNG, SVG, or PDF (several figures, one page each), atomically."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from matplotlib.figure import Figure

from ..formats.files import replaced_atomically

FORMATS = (".png", ".pdf", ".svg")


def save_figures(figures: Figure | Sequence[Figure], path: str | Path, dpi: int = 120) -> None:
    """Save one figure (.png, .pdf, .svg), or several as a multi-page PDF.

    Written to a temporary file in the target folder and renamed, so a failure never leaves
    a partial image under the final name.
    """

    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(f"{path}: figures are written as {', '.join(FORMATS)}")
    if isinstance(figures, Figure):
        figures = [figures]
    if len(figures) > 1 and suffix != ".pdf":
        raise ValueError(f"{path}: several figures need a .pdf (or combine them with figure_grid)")
    with replaced_atomically(path) as tmp:
        if suffix == ".pdf":
            from matplotlib.backends.backend_pdf import PdfPages

            with PdfPages(tmp) as pdf:
                for fig in figures:
                    pdf.savefig(fig)
        else:
            figures[0].savefig(tmp, format=suffix[1:], dpi=dpi)
