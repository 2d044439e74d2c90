"""Event labels that never overlap each other or the data: each label is measured with the
Agg renderer and put on the first row (from the top down) where it collides with no label
already there, in an event strip: an axes of their own above the data axes (`draw_strip`),
sharing their time axis, with the events' lines and nothing else.

Labels are queued while a figure is drawn (`queue_label`) and placed once the figure's layout
is known (`finish_figure`), since their room depends on the final size of the axes; the
strip's height is estimated before (`strip_rows`, `strip_height_in`) with a margin.
"""

from __future__ import annotations

from dataclasses import dataclass

from matplotlib.backends.backend_agg import RendererAgg
from matplotlib.font_manager import FontProperties

GAP_PT = 4.0  # horizontal room kept between labels of a row [pt]
PAD_PT = 3.0  # between a label and its event line, and below the axes top [pt]
ROW_GAP_PT = 1.5  # between rows [pt]
FONT_SIZE = 7.0  # of event labels [pt]
#: behind a label in the event strip: the other events' lines pass under it
BACKGROUND = {"facecolor": "white", "edgecolor": "none", "pad": 0.1}
MAX_STRIP_ROWS = 4  # labels beyond are listed in a note on the last row
DECORATION_IN = 2.2  # a column's width that is not its axes': y label, ticks, legend [in]


@dataclass(frozen=True)
class Label:
    """The text of an event at time `x` (data units of the x axis)."""

    x: float
    text: str
    color: str = "red"
    fontsize: float = FONT_SIZE


def text_size_pt(
    text: str, fontsize: float, dpi: float = 100.0, weight: str = "normal"
) -> tuple[float, float]:
    """(width, height) [pt] of a line of text as the Agg renderer draws it."""
    renderer = RendererAgg(10, 10, dpi)
    prop = FontProperties(size=fontsize, weight=weight)
    width, height, _ = renderer.get_text_width_height_descent(text, prop, ismath=False)
    return width * 72.0 / dpi, height * 72.0 / dpi


def fitted(text: str, fontsize: float, width_pt: float, dpi: float = 100.0) -> str:
    """text, cut with '…' to at most width_pt [pt] wide."""
    cut = text
    while len(cut) > 1 and text_size_pt(cut, fontsize, dpi)[0] > width_pt:
        cut = cut[:-2].rstrip() + "…"
    return cut


def wrapped(
    text: str,
    fontsize: float,
    width_pt: float,
    weight: str = "normal",
    separators: tuple[str, ...] = (" · ", " "),
) -> str:
    """text broken into lines at most width_pt [pt] wide: at its first separator (" · ", as
    in a title naming the file, the trim and the seed), a line still too wide at the next
    (a space), as far as the separators allow."""

    def fits(line: str) -> bool:
        return text_size_pt(line, fontsize, weight=weight)[0] <= width_pt

    if fits(text) or not separators:
        return text
    separator, finer = separators[0], separators[1:]
    lines: list[str] = []
    for part in text.split(separator):
        if lines and fits(f"{lines[-1]}{separator}{part}"):
            lines[-1] = f"{lines[-1]}{separator}{part}"
        else:
            lines.append(part)
    return "\n".join(wrapped(line, fontsize, width_pt, weight, finer) for line in lines)


def _overlaps(a: tuple[float, float], b: tuple[float, float]) -> bool:
    return a[0] < b[1] + GAP_PT and b[0] < a[1] + GAP_PT


def assign_rows(
    positions_pt: list[float], widths_pt: list[float], width_pt: float, max_rows: int
) -> list[tuple[int, str]]:
    """(row, 'right', 'left' or 'start' alignment) of each label, row -1 when no row has room.

    A label ends PAD_PT before its position (right-aligned) unless it would leave the axes on
    the left; then it starts PAD_PT after it, unless it would leave them on the right too: then
    it starts at the axes' left edge ('start', cut to their width). Rows are filled from the
    top.
    """
    rows: list[list[tuple[float, float]]] = []
    order = sorted(range(len(positions_pt)), key=lambda k: positions_pt[k])
    result: list[tuple[int, str]] = [(-1, "right")] * len(positions_pt)
    for k in order:
        x, w = positions_pt[k], widths_pt[k]
        if x - PAD_PT - w >= 0.0:
            align, span = "right", (x - PAD_PT - w, x - PAD_PT)
        elif x + PAD_PT + w <= width_pt:
            align, span = "left", (x + PAD_PT, x + PAD_PT + w)
        else:
            align, span = "start", (0.0, min(w, width_pt))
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


def root_figure(fig):
    """The Figure of a Figure or SubFigure."""
    return fig.figure if getattr(fig, "figure", None) is not None else fig


_root = root_figure


def _line_pt() -> float:
    return text_size_pt("Ag", FONT_SIZE)[1] + ROW_GAP_PT


def strip_rows(labels: list[Label], xlim: tuple[float, float], column_width_in: float) -> int:
    """The rows the labels need in a strip over a column `column_width_in` wide whose x axis
    spans `xlim` (the axes' width estimated on the narrow side), at most MAX_STRIP_ROWS."""
    width_pt = max(0.5 * column_width_in, column_width_in - DECORATION_IN) * 72.0
    x0, x1 = xlim
    positions = [(lab.x - x0) / (x1 - x0) * width_pt for lab in labels]
    widths = [text_size_pt(lab.text, lab.fontsize)[0] for lab in labels]
    rows = assign_rows(positions, widths, width_pt, MAX_STRIP_ROWS)
    return max(1, min(MAX_STRIP_ROWS, 1 + max(r for r, _ in rows)))


def strip_height_in(rows: int) -> float:
    """The height of an event strip of `rows` rows [in] (with half a row to spare)."""
    return ((rows + 0.5) * _line_pt() + 2 * PAD_PT) / 72.0


def draw_strip(ax, labels: list[Label]) -> None:
    """Make `ax` the event strip of its figure: the events' lines, no value axis, and the
    labels queued for placement once the layout is known."""
    for x in sorted({(lab.x, lab.color) for lab in labels}):
        ax.axvline(x[0], color=x[1], linestyle="--", linewidth=1.0, alpha=0.8)
    ax.set_ylim(0.0, 1.0)
    ax.set_yticks([])
    ax.xaxis.set_tick_params(labelbottom=False, length=0)
    for side in ("top", "left", "right"):
        ax.spines[side].set_visible(False)
    ax.set_ylabel("events", fontsize=7, rotation=0, ha="right", va="center")
    ax._fdc_strip = True
    for lab in labels:
        queue_label(ax, lab)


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
    """Place labels in rows under the top of `ax` (its current size; an event strip's whole
    height, else the top 60 %); labels with no room are collected into one note (at the
    bottom of the axes, or on the strip's last row). Returns the Text artists."""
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
    strip = getattr(ax, "_fdc_strip", False)
    max_rows = max(1, int((height_pt - PAD_PT if strip else 0.6 * height_pt) // line))
    positions = [(lab.x - x0) / (x1 - x0) * width_pt for lab in inside]
    rows = assign_rows(positions, [w for w, _ in sizes], width_pt, max_rows)
    if strip and max_rows > 1 and any(r < 0 for r, _ in rows):  # the last row for the note
        max_rows -= 1
        rows = assign_rows(positions, [w for w, _ in sizes], width_pt, max_rows)
    texts, left_over = [], []
    for lab, (row, align) in zip(inside, rows):
        if row < 0:
            left_over.append(lab)
            continue
        dx = {"right": -PAD_PT, "left": PAD_PT, "start": 0.0}[align]
        start = align == "start"
        text = ax.annotate(
            fitted(lab.text, lab.fontsize, width_pt, dpi) if start else lab.text,
            (x0 if start else lab.x, 1.0), xycoords=("data", "axes fraction"),
            xytext=(dx, -PAD_PT - row * line), textcoords="offset points",
            ha="left" if start else align, va="top", fontsize=lab.fontsize, color=lab.color,
            bbox=BACKGROUND if strip else None,
        )  # fmt: skip
        text.set_in_layout(False)
        texts.append(text)
    if left_over:
        note = "; ".join(f"{lab.text} at {lab.x:.4g} s" for lab in left_over)
        at = (PAD_PT, -PAD_PT - max_rows * line) if strip else (PAD_PT, PAD_PT)
        text = ax.annotate(
            note, (0.0, 1.0 if strip else 0.0), xycoords="axes fraction", xytext=at,
            textcoords="offset points", ha="left", va="top" if strip else "bottom", fontsize=6,
            color="0.3", clip_on=strip,
        )  # fmt: skip
        text.set_in_layout(False)
        texts.append(text)
    return texts
