"""Conventions every command follows: JSON on standard output, examples in `--help`, numbers
in tables.

The examples assume a folder holding a copy of the repository's `scenarios/` (and, for
`fdc aircraft import-fdc`, FDC's `aircraft.dat`); those of a command may use the files the
examples of the commands before it in EXAMPLES wrote (a trim file, a results file). They are
run, in this order, by tests/cli/test_cli_examples.py.
"""

from __future__ import annotations

import json
import math
import re

import click

#: command path (after `fdc`) -> example command lines, each with what it does
EXAMPLES: dict[str, list[tuple[str, str]]] = {
    "aircraft show": [("fdc aircraft show beaver", "the bundled Beaver's data, readable"),
                      ("fdc aircraft show testplane --json", "as JSON")],
    "aircraft validate": [("fdc aircraft validate beaver", "exit 0 when valid, 2 when not"),
                          ("fdc aircraft validate beaver --json", "the verdict as JSON")],
    "aircraft import-fdc": [("fdc aircraft import-fdc aircraft.dat -o beaver-fdc.yaml",
                             "FDC's aircraft.dat as a YAML data file")],
    "signals": [("fdc signals --group outputs", "one group of signals"),
                ("fdc signals --json", "every signal with units, as JSON")],
    "schema": [("fdc schema scenario -o scenario.schema.json", "for editors (docs/cli.md)"),
               ("fdc schema campaign", "the campaign files' schema on standard output")],
    "eval": [("fdc eval --set V=40 --set alpha_deg=8", "derivative and outputs at a point"),
             ("fdc eval --set alpha_deg=8 --json", "as JSON")],
    "trim": [("fdc trim --speed 45 --altitude 609.6 -o trim.yaml", "level flight, a trim file"),
             ("fdc trim --speed 40 --turn-rate 3", "a coordinated turn"),
             ("fdc trim --sweep speed=35:55:5 --json", "a sweep, as JSON"),
             ("fdc trim f16 --speed 153 --altitude 3000", "the F-16: its throttle solved")],
    "linearize": [("fdc linearize trim.yaml", "the mode table about the trim above"),
                  ("fdc linearize trim.yaml --matrices -o lin.json", "A, B, C, D and a file")],
    "margins": [("fdc margins scenarios/control/pitch-attitude-hold.yaml",
                 "gain, phase and delay margins of the loops")],
    "nav": [("fdc nav --ils 0,0,0 --runway-heading 90 --at 0,-5000,262", "ILS deviations"),
            ("fdc nav --vor 0,0 --course 45 --at 1000,1000,600 --json", "a VOR, as JSON")],
    "sim": [("fdc sim scenarios/oloop1-elevator-block.yaml --dry-run", "validate, estimate"),
            ("fdc sim scenarios/oloop1-elevator-block.yaml -o oloop1.h5", "FDC's OLOOP1"),
            ("fdc sim scenarios/oloop1-elevator-block.yaml --set time.duration=20 -o short.h5",
             "a scenario field changed")],
    "results": [("fdc results oloop1.h5", "what the results file holds"),
                ("fdc results oloop1.h5 --stats --signals V,theta,q --json", "statistics"),
                ("fdc results oloop1.h5 --export csv -o oloop1.csv", "a CSV time history")],
    "plot": [("fdc plot oloop1.h5 -o oloop1.png", "FDC's standard figures"),
             ("fdc plot oloop1.h5 theta q --time 0:30 -o pitch.png", "chosen signals")],
    "report": [("fdc report oloop1.h5 -o oloop1.html", "one HTML page of the run")],
    "batch": [("fdc batch scenarios/ci -o ci-results --junit ci.xml",
               "a folder of scenarios (--json: the summary as JSON)"),
              ("fdc batch scenarios/ci -o ci-results --report ci.html -q",
               "and one HTML page of the batch")],
    "warmup": [("fdc warmup -j 1 scenarios/ci", "compile what these scenarios need (default: "
                "the bundled ones)")],
    "campaign run": [("fdc campaign run scenarios/campaigns/oloop2-monte-carlo.yaml --dry-run",
                      "the plan of 200 turbulence seeds, nothing run"),
                     ("fdc campaign run scenarios/campaigns/oloop1-speed-grid.yaml",
                      "OLOOP1 at three speeds into oloop1-speed-grid-results/")],
    "campaign plot": [("fdc campaign plot oloop1-speed-grid-results/summary.h5 q_max_abs_deg_s"
                       " --against param.initial.trim.speed", "a metric against a parameter")],
    "server start": [("fdc server start --idle-minutes 60",
                      "a warm server: later commands start in ~0.2 s")],
    "server status": [("fdc server status --json", "whether it runs: pid, socket, idle timeout")],
    "server stop": [("fdc server stop", "stop it (FDC_SERVER=0 bypasses it instead)")],
}  # fmt: skip


def examples_epilog(command_path: str) -> str | None:
    """The `--help` epilog of a command: its examples (None when it has none)."""
    lines = EXAMPLES.get(command_path)
    if not lines:
        return None
    width = max(len(c) for c, _ in lines)
    body = "\n".join(
        f"  {c}\n      {what}" if len(c) > 60 else f"  {c:<{width}}  # {what}" for c, what in lines
    )
    return f"\b\nExamples:\n{body}"


def add_examples(command: click.Command, path: str) -> click.Command:
    """Give a command (and a group's subcommands) its examples, unless it has an epilog; a
    group without examples of its own shows the first of each subcommand's."""
    subcommands = getattr(command, "commands", {})
    if path not in EXAMPLES and subcommands:
        firsts = [EXAMPLES.get(f"{path} {name}", [None])[0] for name in subcommands]
        EXAMPLES[path] = [example for example in firsts if example]
    if command.epilog is None:
        command.epilog = examples_epilog(path)
    for name, sub in subcommands.items():
        add_examples(sub, f"{path} {name}")
    return command


def example_lines(help_text: str) -> list[str]:
    """The example command lines of a `--help` text (the inverse of examples_epilog)."""
    _, _, section = help_text.partition("Examples:")
    return [m[1].rstrip() for m in re.finditer(r"^\s+(fdc [^#\n]*)", section, re.M)]


_printed = {"json": False}


def json_text(data) -> str:
    """The JSON layout of every command: indented by 2, numpy values and paths as their JSON
    equivalents, NaN and infinities as null (strict JSON that any reader accepts)."""
    return json.dumps(_strict(data), indent=2, allow_nan=False, default=_plain)


def echo_json(data) -> None:
    """Print a command's JSON result (or its failure's error object) on standard output: one
    object per command. A command that fails after printing it (a batch with failed runs:
    the object says so) gets no second object from cli/main.json_failure."""
    click.echo(json_text(data))
    _printed["json"] = True


def _strict(value):
    """value with numpy arrays and scalars made plain and non-finite floats made None."""
    if isinstance(value, dict):
        return {k: _strict(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_strict(v) for v in value]
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return _strict(value.tolist())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def json_printed(reset: bool = False) -> bool:
    """Whether echo_json printed since the last reset."""
    printed = _printed["json"]
    if reset:
        _printed["json"] = False
    return printed


def _plain(value):
    """numpy scalars and arrays, paths: their JSON equivalents."""
    if hasattr(value, "tolist"):
        return value.tolist()
    return str(value)


def fixed(value: float, spec: str) -> str:
    """`format(value, spec)` without a minus sign on a value that prints as zero
    ("-0.00000" -> "0.00000", "-0" -> "0"), the width kept."""
    text = format(value, spec)
    try:
        zero = "-" in text and float(text.replace(",", "").replace("_", "")) == 0.0
    except ValueError:  # (not a plain number: "-inf", a percentage)
        return text
    return format(abs(value), spec) if zero else text
