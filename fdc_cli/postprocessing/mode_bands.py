"""The autopilot's modes as labelled bands: one row per axis (symmetric, asymmetric) and per
capture flag, each mode a coloured band named by the mode table ('GS armed', 'LOC coupled',
'GA'), instead of numeric codes on a value axis.

A band's name is written inside it when it fits (measured once the figure is laid out);
the colour key beside the axes names every mode shown, so no text ever overlaps.
"""

from __future__ import annotations

import numpy as np

from ..autopilot.mode_table import ASYMMETRIC, OFF, SYMMETRIC, label
from .labels import GAP_PT, queue_finisher, text_size_pt

# mode signal -> (its phase signal, the mode table, the row's name)
MODE_SIGNALS = {
    "sym_mode": ("sym_phase", SYMMETRIC, "symmetric"),
    "asym_mode": ("asym_phase", ASYMMETRIC, "asymmetric"),
}
CAPTURE_SIGNALS = {
    "loc_captured": "LOC captured",
    "gs_captured": "GS captured",
    "nav_captured": "NAV captured",
    "alt_captured": "ALT captured",
}
PHASE_SIGNALS = {phase for phase, _, _ in MODE_SIGNALS.values()}
TIMELINE_SIGNALS = frozenset({*MODE_SIGNALS, *PHASE_SIGNALS, *CAPTURE_SIGNALS})
MODE_NAMES = [m.name for m in (*SYMMETRIC, *ASYMMETRIC) if m.name != OFF]


def is_timeline_signal(name: str) -> bool:
    """Whether a signal ('autopilot/sym_mode') is drawn as a band row rather than a line."""
    group, _, bare = name.rpartition("/")
    return group.split("/")[0] == "autopilot" and bare in TIMELINE_SIGNALS


def segments(time: np.ndarray, labels: list[str]) -> list[tuple[float, float, str]]:
    """(start, end, label) of the runs of equal labels ('' where not recorded)."""
    out: list[tuple[float, float, str]] = []
    start = 0
    for k in range(1, len(labels) + 1):
        if k == len(labels) or labels[k] != labels[start]:
            end = time[k] if k < len(labels) else time[-1]
            if labels[start]:
                out.append((float(time[start]), float(end), labels[start]))
            start = k
    return out


def _row(values) -> np.ndarray:
    values = np.asarray(values, dtype=float)
    return values[0] if values.ndim == 2 else values  # ensembles: the first member


def mode_labels(codes, phases, table) -> list[str]:
    """The mode-table name of each sample ('' where not recorded or off)."""
    out = []
    phases = np.zeros_like(codes) if phases is None else phases
    for code, phase in zip(codes, phases):
        if not np.isfinite(code) or not 0 <= int(code) < len(table) or table[int(code)].name == OFF:
            out.append("")
        else:
            out.append(label(table, code, phase if np.isfinite(phase) else 0.0))
    return out


def timeline_rows(results, names, mask) -> list[tuple[str, list]]:
    """(row name, segments) of the timeline signals among `names` in the samples of `mask`."""
    t = results.time[mask]
    bare = {n.rpartition("/")[2]: n for n in names if is_timeline_signal(n)}
    rows = []
    for mode, (phase, table, row_name) in MODE_SIGNALS.items():
        if mode in bare:
            codes = _row(results[bare[mode]])[mask]
            phase_name = f"autopilot/{phase}"
            phases = _row(results[phase_name])[mask] if phase_name in results else None
            rows.append((row_name, segments(t, mode_labels(codes, phases, table))))
    for flag, text in CAPTURE_SIGNALS.items():
        if flag in bare:
            values = _row(results[bare[flag]])[mask]
            on = [text if np.isfinite(v) and v != 0 else "" for v in values]
            found = segments(t, on)
            if found:
                rows.append((text.replace(" captured", " capture"), found))
    return rows


def band_color(text: str) -> tuple[str, float]:
    """(colour, alpha) of a band: one colour per mode, armed/climbing phases lighter."""
    if text.endswith(" captured"):
        return "0.45", 0.6
    name = text.split()[0]
    index = MODE_NAMES.index(name) if name in MODE_NAMES else len(MODE_NAMES)
    light = text.endswith((" armed", " climbing"))
    return f"C{index % 10}", 0.35 if light else 0.8


def draw_timeline(ax, rows: list[tuple[str, list]], note: str = "") -> None:
    """Draw the rows as bands on ax (top row first), with a colour key beside the axes."""
    from matplotlib.patches import Patch

    n = len(rows)
    seen: dict[str, Patch] = {}
    for k, (_, found) in enumerate(rows):
        y = n - 1 - k
        for start, end, text in found:
            color, alpha = band_color(text)
            ax.broken_barh([(start, max(end - start, 0.0))], (y - 0.38, 0.76),
                           facecolors=color, alpha=alpha, edgecolor="none")  # fmt: skip
            seen.setdefault(text, Patch(facecolor=color, alpha=alpha, label=text))
    ax.set_ylim(-0.6, n - 0.4)
    ax.set_yticks(range(n), [name for name, _ in reversed(rows)], fontsize=8)
    ax.tick_params(axis="y", length=0)
    ax.grid(True, axis="x", alpha=0.4)
    ax.set_ylabel("modes" + (f" ({note})" if note else ""), fontsize=8)
    if seen:
        ax.legend(handles=list(seen.values()), fontsize=7, loc="upper left",
                  bbox_to_anchor=(1.005, 1.0), borderaxespad=0.0, frameon=False)  # fmt: skip
    queue_finisher(ax, lambda a: _name_bands(a, rows))


def _name_bands(ax, rows) -> list:
    """Write each band's name inside it where it fits (called once the layout is known)."""
    root = ax.figure.figure if getattr(ax.figure, "figure", None) is not None else ax.figure
    box = ax.get_window_extent()
    x0, x1 = ax.get_xlim()
    scale = box.width * 72.0 / root.dpi / (x1 - x0)  # pt per second
    texts = []
    n = len(rows)
    for k, (_, found) in enumerate(rows):
        for start, end, text in found:
            lo, hi = max(start, x0), min(end, x1)
            width, _ = text_size_pt(text, 7.0, root.dpi)
            if (hi - lo) * scale < width + 2 * GAP_PT:
                continue
            item = ax.text(0.5 * (lo + hi), n - 1 - k, text, ha="center", va="center",
                           fontsize=7, clip_on=True)  # fmt: skip
            item.set_in_layout(False)
            texts.append(item)
    return texts
