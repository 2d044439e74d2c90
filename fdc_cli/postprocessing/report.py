"""`fdc report`: one self-contained HTML page for a run (a results file), a batch or a
campaign (its summary): metadata, trim, checks with pass/fail, the autopilot's mode-change
log, warnings, the figures (embedded PNG) and the scenario or campaign text.

    page = run_page(read_results("oloop1.h5"), "oloop1.h5")
    page = summary_page(*read_summary_h5("summary.h5"), "summary.h5")
    write_page(page, "report.html")
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from ..units import RAD_TO_DEG
from . import html_page as h
from .events import mode_log

FIGURE_DPI = 80
MAX_ROWS = 500  # rows of a summary's run table
MAX_RUN_FIGURES = 12  # runs of a batch whose figures are shown
ANGLE_STATES = ("alpha", "beta", "p", "q", "r", "psi", "theta", "phi")
ANGLE_INPUTS = ("deltae", "deltaa", "deltar", "deltaf")
CONDITION_UNITS = {"speed": "m/s", "altitude": "m", "rpm": "rpm", "pz": "inHg", "climb_rate": "m/s",
                   "radius": "m"}  # fmt: skip
ANGLE_CONDITION = {"heading": "deg", "gamma": "deg", "bank": "deg", "flaps": "deg",
                   "turn_rate": "deg/s", "pitch_rate": "deg/s", "roll_rate": "deg/s"}  # fmt: skip


def _json(value, default):
    if isinstance(value, str):
        try:
            return json.loads(value)
        except ValueError:
            return default
    return default if value is None else value


def _number(value) -> str:
    if isinstance(value, bool) or value is None:
        return "" if value is None else ("yes" if value else "no")
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        value = float(value)
        return "" if math.isnan(value) else f"{0.0 if value == 0 else value:.6g}"
    return str(value)


def _description(text: str) -> str:
    try:
        import yaml

        data = yaml.safe_load(text or "")
    except Exception:  # the scenario text is shown as it is either way
        return ""
    return str(data.get("description") or "") if isinstance(data, dict) else ""


def _overview(results, name: str) -> str:
    meta = results.metadata
    step = meta.get("step")
    pairs = [
        ("results file", name),
        ("scenario", meta.get("scenario_file")),
        ("description", _description(str(meta.get("scenario_text") or ""))),
        ("aircraft", meta.get("aircraft")),
        ("members", results.members),
        ("seed", meta.get("seed")),
        ("model", meta.get("model")),
        ("integrator", f"{meta.get('integrator')}, step {_number(step)} s" if step else None),
        ("duration", f"{_number(meta.get('duration'))} s"),
        ("simulated", f"{_number(meta.get('simulated_time'))} s"),
        ("complete", _number(bool(meta.get("complete")))),
        ("stop reason", meta.get("stop_reason")),
        ("wall time", f"{float(meta.get('wall_time') or 0):.2f} s"),
        ("fdc version", meta.get("fdc_version")),
        ("created", meta.get("created")),
    ]
    return h.section("Run", h.key_values(pairs), "run")


def _checks(results) -> str:
    outcomes = _json(results.metadata.get("checks"), [])
    if not outcomes:
        return h.section("Checks", h.paragraph("The scenario has no checks."), "checks")
    passed = sum(bool(o.get("passed")) for o in outcomes)
    rows = [
        (o.get("name"), o.get("type"), h.verdict(o.get("passed"), bool(o.get("error"))),
         _number(o.get("value")), o.get("limit"), o.get("message"))
        for o in outcomes
    ]  # fmt: skip
    text = h.paragraph(f"{passed} of {len(outcomes)} checks passed.")
    table = h.table(("check", "type", "result", "value", "limit", "message"), rows)
    return h.section("Checks", text + table, "checks")


def _warnings(results) -> str:
    found = list(_json(results.metadata.get("warnings"), []))
    found += [f"trim: {w}" for w in (results.trim or {}).get("warnings") or []]
    if not found:
        return h.section("Warnings", h.paragraph("None."), "warnings")
    items = "".join(h.element("li", h.text(w), class_="warn") for w in found)
    return h.section("Warnings", h.element("ul", items), "warnings")


def _trim(results, deg: bool) -> str:
    trim = results.trim or {}
    if not trim:
        return ""
    condition = trim.get("condition") or {}
    parts = []
    if condition:
        shown = []
        for key, value in condition.items():
            if value is None:
                continue
            unit = ANGLE_CONDITION.get(key)
            if unit and isinstance(value, (int, float)):
                factor = RAD_TO_DEG if deg else 1.0
                unit = unit if deg else unit.replace("deg", "rad")
                shown.append((f"{key} [{unit}]", _number(value * factor)))
            elif key in CONDITION_UNITS:
                shown.append((f"{key} [{CONDITION_UNITS[key]}]", _number(value)))
            else:
                shown.append((key, _number(value)))
        parts.append(h.element("h3", "condition") + h.key_values(shown))
    for title, values, angles in (("state", trim.get("state"), ANGLE_STATES),
                                  ("inputs", trim.get("inputs"), ANGLE_INPUTS)):  # fmt: skip
        if isinstance(values, dict) and values:
            rows = []
            for key, value in values.items():
                factor = RAD_TO_DEG if deg and key in angles else 1.0
                unit = results.units_of(key) if key in results else ""
                if factor != 1.0:
                    unit = {"rad": "deg", "rad/s": "deg/s"}.get(unit, unit)
                rows.append((key, _number(float(value) * factor), unit))
            parts.append(h.element("h3", title) + h.table(("signal", "value", "units"), rows,
                                                          (False, True, False)))  # fmt: skip
    verdict = "converged" if trim.get("converged") else "NOT converged"
    summary = h.paragraph(f"Trim {verdict}; residual norm {_number(trim.get('residual_norm'))}.")
    return h.section("Trim", summary + "".join(parts), "trim")


def _modes(results) -> str:
    log = mode_log(results)
    if not log:
        return ""
    rows = [(f"{float(e['time']):.2f}", e.get("symmetric", ""), e.get("asymmetric", ""))
            for e in log]  # fmt: skip
    note = " (first member)" if results.members is not None else ""
    table = h.table(("t [s]", "symmetric", "asymmetric"), rows, (True, False, False))
    return h.section(f"Autopilot mode changes{note}", table, "modes")


def run_presets(results) -> list[str]:
    """The presets a run's page shows: FDC's figures, then those of what the run has."""
    groups = {g.split("/")[0] for g in results.groups}
    chosen = ["fdc"]
    if "autopilot" in groups:
        chosen.append("autopilot")
        if "navigation" in groups:
            chosen.append("approach")
    elif "navigation" in groups:
        chosen.append("navigation")
    if "control" in groups:
        chosen.append("control")
    if "turbulence" in groups:
        chosen.append("wind")
    return chosen


def _figures(results, name: str, deg: bool, dpi: int = FIGURE_DPI) -> str:
    from . import plots

    run = plots.Run(results, Path(name).name, name)
    blocks = []
    for preset in run_presets(results):
        try:
            figures = plots.preset_figures(run, preset, deg=deg)
        except KeyError:
            continue
        specs = plots.available_specs([run], preset)
        for spec, figure in zip(specs, figures):
            blocks.append(h.figure_block(figure, f"{preset}: {spec.title}", dpi))
    return h.section("Figures", "".join(blocks), "figures")


def run_page(results, name: str, *, deg: bool = True) -> str:
    """The HTML page of one results file (`name`: how the page names it)."""
    meta = results.metadata
    scenario = Path(str(meta.get("scenario_file") or name)).name
    body = [
        _overview(results, name),
        _checks(results),
        _warnings(results),
        _trim(results, deg),
        _modes(results),
        _figures(results, name, deg),
        h.section("Scenario", h.preformatted(str(meta.get("scenario_text") or "")), "scenario"),
    ]
    status = "complete" if meta.get("complete") else f"stopped: {meta.get('stop_reason')}"
    return h.document(f"fdc report: {scenario}", [b for b in body if b],
                      f"{name} · {status} · fdc {meta.get('fdc_version', '')}")  # fmt: skip


def write_page(page: str, path: str | Path) -> None:
    """Write a page atomically (UTF-8)."""
    from ..formats.files import write_text_atomic

    write_text_atomic(Path(path), page)


# -- batches and campaigns ----------------------------------------------------------------------


def columns_of(records: Sequence[dict]) -> dict[str, list]:
    """{column: values} of batch or campaign records (the summary's columns)."""
    from ..batch.summary import summary_rows

    columns, rows = summary_rows(list(records))
    return {c: [row.get(c) for row in rows] for c in columns}


def _numeric(values) -> np.ndarray | None:
    try:
        array = np.asarray([np.nan if v is None or v == "" else v for v in values], dtype=float)
    except (TypeError, ValueError):
        return None
    return array if np.isfinite(array).any() else None


def _metric_columns(columns: Mapping[str, Sequence]) -> list[str]:
    from ..batch.summary import BASE_COLUMNS

    return [c for c in columns if c not in BASE_COLUMNS and not c.startswith(("param.", "check."))
            and _numeric(columns[c]) is not None]  # fmt: skip


def _check_counts(columns) -> str:
    names = [c for c in columns if c.startswith("check.") and not c.endswith(".value")]
    if not names:
        return h.section("Checks", h.paragraph("No checks."), "checks")
    rows = []
    for name in names:
        values = [str(v) for v in columns[name]]
        counts = {word: values.count(word) for word in ("PASS", "FAIL", "ERROR")}
        ok = counts["FAIL"] == 0 and counts["ERROR"] == 0
        rows.append((name[len("check."):], h.verdict(ok), counts["PASS"], counts["FAIL"],
                     counts["ERROR"]))  # fmt: skip
    table = h.table(("check", "all runs", "passed", "failed", "errors"), rows,
                    (False, False, True, True, True))  # fmt: skip
    return h.section("Checks", table, "checks")


def _run_table(columns) -> str:
    names = list(columns)
    count = len(next(iter(columns.values()), []))
    checks = [c for c in names if c.startswith("check.")]
    many = len(checks) > 12  # then the failed_checks column says which failed
    shown = [c for c in names if not c.endswith(".value") and c != "file"
             and not (many and c.startswith("check."))]  # fmt: skip
    rows = []
    for k in range(min(count, MAX_ROWS)):
        row = []
        for c in shown:
            value = columns[c][k]
            if c == "status" or (
                c.startswith("check.") and str(value) in ("PASS", "FAIL", "ERROR")
            ):
                word = str(value)
                row.append(h.verdict(word in ("PASS", "passed"), word == "ERROR"))
                if c == "status" and word not in ("PASS", "passed"):
                    row[-1] = ("markup", h.element("span", h.text(word), class_="fail"))
            else:
                row.append(_number(value))
        rows.append(row)
    note = h.paragraph(f"The first {MAX_ROWS} of {count} runs.") if count > MAX_ROWS else ""
    return h.section("Runs", note + h.table(shown, rows), "runs")


def _summary_figures(columns, attrs, path, dpi: int) -> list[str]:
    from .campaign_plots import campaign_figure

    columns = {k: list(v) for k, v in columns.items()}
    blocks = []
    parameters = [c for c in columns if c.startswith("param.") and _numeric(columns[c]) is not None
                  and len({str(v) for v in columns[c]}) > 1]  # fmt: skip
    others = [c for c in columns if c.startswith("param.") and c not in parameters
              and len({str(v) for v in columns[c]}) > 1]  # fmt: skip
    for metric in _metric_columns(columns)[:8]:
        figure = campaign_figure(columns, metric, attrs=attrs, path=path)
        blocks.append(h.figure_block(figure, f"{metric}: histogram over the runs", dpi))
        if parameters:
            color = (parameters[1:] + others)[:1]
            figure = campaign_figure(columns, metric, parameters[0], color=color[0] if color else
                                     None, attrs=attrs, path=path)  # fmt: skip
            blocks.append(h.figure_block(figure, f"{metric} against {parameters[0]}", dpi))
    return blocks


def _run_figures(columns, base: Path, deg: bool, dpi: int) -> list[str]:
    """The FDC figures of each run of a batch whose results file exists (the first few)."""
    from ..formats.hdf5_results import read_results
    from . import plots

    blocks = []
    ids = columns.get("id") or []
    for k, file in enumerate((columns.get("file") or [])[:MAX_RUN_FIGURES]):
        path = Path(str(file or ""))
        path = path if path.is_absolute() or path.is_file() else base / path
        if not file or not path.is_file():
            continue
        try:
            results = read_results(path, guard=True)
            figure = plots.figure_grid(plots.Run(results, path.name, str(path)), "fdc", deg=deg)
        except Exception as exc:  # a damaged file is reported on the page, not fatal
            blocks.append(h.paragraph(f"{path}: no figure ({exc})", "warn"))
            continue
        name = ids[k] if k < len(ids) else path.name
        blocks.append(h.figure_block(figure, f"run {name}: FDC's figures", dpi))
    return blocks


def summary_page(columns: Mapping[str, Sequence], attrs: Mapping, name: str, *,
                 deg: bool = True, title: str | None = None) -> str:  # fmt: skip
    """The HTML page of a batch or campaign summary ({column: values}, its attributes)."""
    attrs = dict(attrs or {})
    statuses = [str(s) for s in columns.get("status", [])]
    counts = {s: statuses.count(s) for s in dict.fromkeys(statuses)}
    campaign = attrs.get("campaign_file")
    kind = "campaign" if campaign else "batch"
    heading = title or f"fdc report: {kind} {Path(str(campaign)).name if campaign else name}"
    text = str(attrs.get("campaign_text") or "")
    pairs = [("summary", name), ("campaign file", campaign), ("description", _description(text)),
             ("campaign seed", attrs.get("campaign_seed")), ("runs", len(statuses)),
             ("outcome", ", ".join(f"{n} {s}" for s, n in counts.items())),
             ("complete", _number(bool(attrs.get("complete", True))))]  # fmt: skip
    body = [h.section("Overview", h.key_values(pairs), "overview"), _check_counts(columns),
            _run_table(columns)]  # fmt: skip
    if campaign:  # variations of one scenario: the metrics' spread over the runs
        figures = _summary_figures(columns, attrs, name, FIGURE_DPI)
    else:  # different scenarios: each run's figures
        figures = _run_figures(columns, Path(name).parent, deg, FIGURE_DPI)
    if figures:
        body.append(h.section("Figures", "".join(figures), "figures"))
    if text:
        body.append(h.section("Campaign file", h.preformatted(text), "campaign"))
    passed = all(s == "passed" for s in statuses)
    return h.document(heading, body, f"{len(statuses)} runs · "
                      f"{'all passed' if passed else 'not all passed'}")  # fmt: skip
