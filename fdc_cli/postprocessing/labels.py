"""Event labels that never overlap: each label is measured with the Agg renderer and put on
the first row (from the top of its axes down) where it collides with no label already there.

Labels are queued while a figure is drawn (`queue_label`) and placed once the figure's layout
is known (`finish_figure`), since their room depends on the final size of the axes.
"""

from __future__ import annotations

from dataclasses import dataclass

from matplotlib.backends.backend_agg import RendererAgg
from matplotlib.font_manager import FontProperties

GAP_PT = 4.0  # horizontal room kept between labels of a row [pt]
PAD_PT = 3.0  # between a label and its event line, and below the axes top [pt]
ROW_GAP_PT = 1.5  # between rows [pt]


@dataclass(frozen=True)
class Label:
    """The text of an event at time `x` (data units of the x axis)."""

    x: float
    text: str
    color: str = "red"
    fontsize: float = 7.0


def text_size_pt(text: str, fontsize: float, dpi: float = 100.0) -> tuple[float, float]:
    """(width, height) [pt] of a line of text as the Agg renderer draws it."""
    renderer = RendererAgg(10, 10, dpi)
    prop = FontProperties(size=fontsize)
    width, height, _ = renderer.get_text_width_height_descent(text, prop, ismath=False)
    return width * 72.0 / dpi, height * 72.0 / dpi


def _overlaps(a: tuple[float, float], b: tuple[float, float]) -> bool:
    return a[0] < b[1] + GAP_PT and b[0] < a[1] + GAP_PT


def assign_rows(
    positions_pt: list[float], widths_pt: list[float], width_pt: float, max_rows: int
) -> list[tuple[int, str]]:
    """(row, 'right' or 'left' alignment) of each label, row -1 when no row has room.

    A label ends PAD_PT before its position (right-aligned) unless it would leave the axes on
    the left; then it starts PAD_PT after it. Rows are filled from the top.
    """
    rows: list[list[tuple[float, float]]] = []
    order = sorted(range(len(positions_pt)), key=lambda k: positions_pt[k])
    result: list[tuple[int, str]] = [(-1, "right")] * len(positions_pt)
    for k in order:
        x, w = positions_pt[k], widths_pt[k]
        align = "right" if x - PAD_PT - w >= 0.0 or x + PAD_PT + w > width_pt else "left"
        span = (x - PAD_PT - w, x - PAD_PT) if align == "right" else (x + PAD_PT, x + PAD_PT + w)
        for row in range(max_rows):
            if row == len(rows):
                rows.append([])
            if not any(_overlaps(span, other) for other in rows[row]):
                rows[row].append(span)
                result[k] = (row, align)
                break
    return result


def queue_finisher(ax, finish) -> None:
    """Queue finish(ax) -> [Text], run by finish_figure once the layout is known."""
    if not hasattr(ax, "_fdc_finishers"):
        ax._fdc_finishers = []
    ax._fdc_finishers.append(finish)


def queue_label(ax, label: Label) -> None:
    """Queue an event label for `ax`; placed (with the others of ax) by finish_figure."""
    if not getattr(ax, "_fdc_labels", None):
        ax._fdc_labels = []
        queue_finisher(ax, lambda a: place_labels(a, a._fdc_labels))
    ax._fdc_labels.append(label)


def _root(fig):
    return fig.figure if getattr(fig, "figure", None) is not None else fig


def finish_figure(fig) -> list:
    """Lay the figure out, then place the queued labels and band names of its axes (once);
    returns the Text artists added."""
    root = _root(fig)
    queued = [ax for ax in _all_axes(root) if getattr(ax, "_fdc_finishers", None)]
    if not queued:
        return []
    root.draw_without_rendering()
    texts = []
    for ax in queued:
        finishers, ax._fdc_finishers = ax._fdc_finishers, []
        for finish in finishers:
            texts += finish(ax)
        ax._fdc_labels = []
    return texts


def _all_axes(fig) -> list:
    found = list(fig.axes)
    for sub in fig.subfigs:
        found += _all_axes(sub)
    return found


def place_labels(ax, labels: list[Label]) -> list:
    """Place labels in rows under the top of `ax` (its current size); labels with no room are
    collected into one note at the bottom of the axes. Returns the Text artists."""
    root = _root(ax.figure)
    dpi = root.dpi
    box = ax.get_window_extent()
    width_pt, height_pt = box.width * 72.0 / dpi, box.height * 72.0 / dpi
    x0, x1 = ax.get_xlim()
    inside = [lab for lab in labels if min(x0, x1) <= lab.x <= max(x0, x1)]
    if not inside:
        return []
    sizes = [text_size_pt(lab.text, lab.fontsize, dpi) for lab in inside]
    line = max(h for _, h in sizes) + ROW_GAP_PT
    max_rows = max(1, int(0.6 * height_pt // line))
    positions = [(lab.x - x0) / (x1 - x0) * width_pt for lab in inside]
    rows = assign_rows(positions, [w for w, _ in sizes], width_pt, max_rows)
    texts, left_over = [], []
    for lab, (row, align) in zip(inside, rows):
        if row < 0:
            left_over.append(lab)
            continue
        dx = -PAD_PT if align == "right" else PAD_PT
        text = ax.annotate(
            lab.text, (lab.x, 1.0), xycoords=("data", "axes fraction"),
            xytext=(dx, -PAD_PT - row * line), textcoords="offset points",
            ha=align, va="top", fontsize=lab.fontsize, color=lab.color,
        )  # fmt: skip
        text.set_in_layout(False)
        texts.append(text)
    if left_over:
        note = "; ".join(f"{lab.text} at {lab.x:.4g} s" for lab in left_over)
        text = ax.annotate(
            note, (0.0, 0.0), xycoords="axes fraction", xytext=(PAD_PT, PAD_PT),
            textcoords="offset points", ha="left", va="bottom", fontsize=6, color="0.3",
        )  # fmt: skip
        text.set_in_layout(False)
        texts.append(text)
    return texts
