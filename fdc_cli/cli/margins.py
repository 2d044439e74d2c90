"""`fdc margins`: gain, phase and delay margins of a scenario's control loops."""

from __future__ import annotations

import math

import click

from ..errors import UsageError
from .conventions import fixed

COLUMNS = (
    ("loop", "{:<16}", 16),
    ("GM [dB]", "{:>9.2f}", 9),
    ("w180 [rad/s]", "{:>13.4g}", 13),
    ("PM [deg]", "{:>10.2f}", 10),
    ("wc [rad/s]", "{:>12.4g}", 12),
    ("DM [s]", "{:>10.4g}", 10),
)


def _cell(value, fmt: str, width: int) -> str:
    if value is None:
        return f"{'—':>{width}}"
    if isinstance(value, float) and math.isinf(value):
        return f"{'inf' if value > 0 else '-inf':>{width}}"
    return fixed(value, fmt[2:-1])


def format_margins(rows, title: str) -> str:
    """The margins table: one row per loop (LoopMargins)."""
    head = "".join(f"{name:<{w}}" if k == 0 else f"{name:>{w}}"
                   for k, (name, _, w) in enumerate(COLUMNS))  # fmt: skip
    lines = [title, "", head]
    for m in rows:
        values = (m.loop, m.gain_margin_db, m.phase_crossover, m.phase_margin_deg,
                  m.gain_crossover, m.delay_margin)  # fmt: skip
        lines.append("".join(_cell(v, f, w) for v, (_, f, w) in zip(values, COLUMNS)))
    notes = dict.fromkeys(n for m in rows for n in m.notes)
    lines += [
        "",
        "GM: gain margin at the phase crossover w180; PM: phase margin at the gain crossover "
        "wc; DM: delay margin",
        *(f"note: {n}" for n in notes),
    ]
    return "\n".join(lines)


@click.command("margins")
@click.argument("scenario_file", type=click.Path(dir_okay=False))
@click.option(
    "--loop",
    "loops",
    multiple=True,
    metavar="NAME",
    help="break the loop here: an aircraft input driven by control.outputs (e.g. deltae) or "
    "a control block (repeatable; default: every input the control section drives)",
)
@click.option(
    "--at",
    "at_time",
    type=float,
    metavar="TIME",
    help="the time [s] of the analysis, after simulating to it (default: t = 0, the trimmed start)",
)
@click.option("--json", "as_json", is_flag=True, help="print the margins as JSON")
@click.option(
    "--plot",
    type=click.Path(dir_okay=False),
    help="save Bode and Nichols charts of the broken loops with the margins marked "
    "(.png, .svg, .pdf)",
)
def margins(scenario_file, loops, at_time, as_json, plot):
    """Stability margins of the control loops of a scenario's `control:` section.

    Each loop is broken at the named point; the loop transfer function L(s) (negative
    feedback) is linearised about the closed loop's operating point, and its gain, phase and
    delay margins are computed with python-control.
    """
    from ..formats.scenario_file import read_scenario
    from ..postprocessing.figure_files import FORMATS
    from ..simulation.loops import loop_choices
    from ..simulation.loops import margins as loop_margins

    if plot and not str(plot).lower().endswith(FORMATS):
        raise UsageError(f"--plot {plot}: images are written as {', '.join(FORMATS)}")
    loaded = read_scenario(scenario_file)
    if plot:
        from ..formats.outputs import check_outputs

        check_outputs({"--plot": plot}, [loaded.path])
    section = loaded.scenario.control
    if section is None:
        raise UsageError(f"{scenario_file}: the scenario has no control section (no loops)")
    if not loops:
        loops = [n for n in loop_choices(section) if n in section.outputs]
        if not loops:
            raise UsageError(
                f"{scenario_file}: no block drives an aircraft input; name a loop with --loop "
                f"(the blocks: {', '.join(section.blocks)})"
            )
    results = loop_margins(loaded.scenario, loaded.resources, list(loops), at_time)
    if plot:
        _plot(plot, results)
    t = results[0][0].info["time"]
    if as_json:
        rows = []
        for model, m in results:
            extra = {k: model.info[k] for k in ("break_input", "signal")}
            rows.append({**m.to_dict(), **extra})
        from .conventions import echo_json

        echo_json({"scenario": str(scenario_file), "time": t, "loops": rows})
        return
    title = (
        f"loop margins of {scenario_file} at t = {t:g} s (each loop broken alone, the others "
        "closed)"
    )
    click.echo(format_margins([m for _, m in results], title))


def _plot(path, results) -> None:
    from ..analysis.margins import loop_response
    from ..postprocessing.loop_plots import loop_figures

    items = [(loop_response(model, margins=m), m) for model, m in results]
    titles = []
    for model, m in results:
        signal = model.info["signal"]
        minus = signal[1:] if signal.startswith("-") else f"−{signal}"
        titles.append(f"loop broken at {m.loop}: L(s) = {minus}/{model.info['break_input']}")
    loop_figures(items, path, titles=titles)
