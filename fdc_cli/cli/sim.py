"""`fdc sim` and `fdc schema`."""

from __future__ import annotations

import contextlib
import json
import sys
import time
from pathlib import Path
from typing import NoReturn

import click

from ..errors import ExitStatus, FdcError


class SimulationStopped(FdcError):
    """A model-validity guard stopped the run; partial results were written."""

    exit_status = ExitStatus.SIM_STOPPED


class ChecksFailed(FdcError):
    """One or more of the scenario's checks failed (the results file records them)."""

    exit_status = ExitStatus.CHECK_FAILED


class Progress:
    """A progress bar on stderr, shown only on a terminal and only after the first second."""

    def __init__(self, enabled: bool, total_time: float):
        self.enabled = enabled and sys.stderr.isatty()
        self.total_time = total_time
        self.started = time.perf_counter()
        self.shown = False

    def __call__(self, fraction: float) -> None:
        if not self.enabled or time.perf_counter() - self.started < 1.0:
            return
        width = 30
        filled = round(width * fraction)
        bar = "#" * filled + "-" * (width - filled)
        sys.stderr.write(
            f"\r[{bar}] {fraction * 100:5.1f}%  t = {fraction * self.total_time:.1f} s"
        )
        sys.stderr.flush()
        self.shown = True

    def close(self) -> None:
        if self.shown:
            sys.stderr.write("\n")


@click.command()
@click.argument("scenario_file", type=click.Path(dir_okay=False))
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    help="results file (default: SCENARIO name with .h5, in the current folder)",
)
@click.option(
    "--set",
    "overrides",
    multiple=True,
    metavar="PATH=VALUE",
    help="override a scenario field, e.g. --set time.duration=60 "
    "--set inputs.deltae[0].amplitude_deg=2 (repeatable)",
)
@click.option("-q", "--quiet", is_flag=True, help="no progress bar and no summary")
@click.option(
    "--dry-run",
    is_flag=True,
    help="validate the scenario and the files it names, estimate the run's size; run nothing",
)
@click.option(
    "--allow-large",
    is_flag=True,
    help="run even when the run's estimated memory or length exceeds the limits",
)
@click.option(
    "--compress",
    type=click.Choice(("gzip", "lzf")),
    is_flag=False,
    flag_value="gzip",
    default=None,
    help="compress the results file: gzip (smallest; the default of a bare --compress) or "
    "lzf (faster); docs/hdf5-results.md gives sizes",
)
@click.option(
    "--json",
    "as_json",
    is_flag=True,
    help="print the run's summary (or the --dry-run plan) as JSON",
)
def sim(scenario_file, output, overrides, quiet, dry_run, allow_large, compress, as_json):
    """Simulate a scenario file (YAML or TOML) and write one HDF5 results file.

    A run estimated to need more than half the machine's memory (or more than 1e10
    member-steps) is refused with exit status 2 unless --allow-large. Exit status 4 when a
    model-validity guard stopped the run (the partial results are written and marked
    incomplete), 5 when one of the scenario's `checks:` failed (the results file records
    every check), 130 when interrupted with Ctrl-C and 143 on SIGTERM (partial results
    written and marked incomplete, beside a complete file of the same name, if any).
    """
    from ..formats.outputs import check_outputs
    from ..formats.scenario_file import read_scenario
    from ..simulation.budget import check_size
    from ..simulation.engine import SimulationInterrupted, UnknownSignals, simulate

    loaded = read_scenario(scenario_file, overrides)
    size = check_size(loaded.scenario, allow_large, str(loaded.path))
    if dry_run:
        if as_json:
            from .conventions import echo_json

            echo_json({"ok": True, "exit_status": 0, "file": str(loaded.path), **vars(size),
                       "file_bytes": size.file_bytes})  # fmt: skip
        else:
            click.echo(plan(loaded, size))
        return
    out = Path(output) if output else Path.cwd() / (Path(scenario_file).stem + ".h5")
    check_outputs({"-o": out}, run_inputs(loaded))
    warn_size(size, compress)
    progress = Progress(not (quiet or as_json), loaded.scenario.time.duration)
    from ..formats.results_file import ResultsFile

    with ResultsFile(out, size.file_bytes, compress) as sink:
        try:
            results = simulate(
                loaded.scenario,
                loaded.resources,
                scenario_text=loaded.text,
                scenario_file=str(loaded.path),
                progress=progress,
                allow_large=True,  # checked above
                sink=sink,
            )
        except UnknownSignals as exc:  # a check of a signal the run does not record
            progress.close()
            raise loaded.problems(exc.problems) from None
        except SimulationInterrupted as stop:
            progress.close()
            write_interrupted(stop.results, out, sink)
        progress.close()
        outcomes = []
        if loaded.scenario.checks:
            from ..simulation.checks import evaluate_checks, outcomes_json

            outcomes = evaluate_checks(loaded.scenario.checks, results)
            results.metadata["checks"] = outcomes_json(outcomes)
            results.metadata["checks_passed"] = all(o.passed for o in outcomes)
        write_complete(results, out, sink)
    _report(results, out, outcomes, quiet, as_json)


def _report(results, out: Path, outcomes, quiet: bool, as_json: bool) -> None:
    """The summary, the warnings and the checks of a finished run; the error it ends with."""
    from ..simulation.checks import format_outcomes

    failed = [o for o in outcomes if not o.passed]
    failure = _failure(results, out, outcomes)
    if as_json:
        summary_json(results, out, outcomes, failure)
    elif not quiet:
        click.echo(summary(results, out))
    warn(results)
    if outcomes and not as_json and (failed or not quiet):
        click.echo(format_outcomes(outcomes))
    if failure is not None:
        raise failure


#: a results file larger than this [bytes] is announced before the run
LARGE_FILE = 2 * 2**30


def warn_size(size, compression: str | None) -> None:
    """One line on stderr when the run's results file will exceed LARGE_FILE."""
    from ..simulation.budget import format_bytes

    if size.file_bytes <= LARGE_FILE:
        return
    what = f"{size.members:,} members × " if size.members > 1 else ""
    hint = "" if compression else ", or use --compress"
    click.echo(
        f"fdc: warning: the results file will hold about {format_bytes(size.file_bytes)} "
        f"({what}{size.samples:,} samples × {size.columns} signals"
        f"{', before compression' if compression else ''}); record fewer groups (record) or "
        f"lengthen time.output_interval{hint}",
        err=True,
    )


def _failure(results, out: Path, outcomes) -> FdcError | None:
    """The error a finished run ends with: stopped by a guard (4), a check failed (5)."""
    if not results.metadata["complete"]:
        return SimulationStopped(
            f"simulation stopped: {results.metadata['stop_reason']}; partial results written "
            f"to {out} (marked incomplete)"
        )
    failed = [o for o in outcomes if not o.passed]
    if failed:
        return ChecksFailed(
            f"{len(failed)} of {len(outcomes)} checks failed: "
            + "; ".join(f"{o.name}: {o.message}" for o in failed)
        )
    return None


def run_inputs(loaded) -> list[Path]:
    """The files a run reads: the scenario, its aircraft data file and its trim file."""
    files = [loaded.path]
    aircraft_file = getattr(loaded.resources.aircraft, "file", None)
    if aircraft_file:
        files.append(Path(aircraft_file))
    if loaded.scenario.initial.trim_file:
        files.append(loaded.base_dir / loaded.scenario.initial.trim_file)
    return files


def write_interrupted(results, out: Path, sink) -> NoReturn:
    """Finish the results file `sink` (formats/results_file.ResultsFile) with the partial
    results of an interrupted run (beside `out` when `out` holds complete results: never
    replace a good result by a worse one) and exit 130 or 143."""
    from ..formats.hdf5_results import holds_complete_results
    from ..formats.interrupts import interrupt_name, interrupt_status

    target = out.with_name(f"{out.stem}.partial{out.suffix}")
    kept = f"; the complete results in {out} are kept" if holds_complete_results(out) else ""
    target = target if kept else out
    with contextlib.suppress(KeyboardInterrupt):  # another signal while writing: written anyway
        sink.finish(results, target)
    click.echo(
        f"fdc: {interrupt_name()}; partial results written to {target} (marked incomplete){kept}",
        err=True,
    )
    raise SystemExit(int(interrupt_status()))


def write_complete(results, out: Path, sink) -> None:
    """Finish the results file `sink` with the results of a finished run; a signal during
    the write is acted on after it (exit 130 or 143, the file complete)."""
    from ..formats.interrupts import interrupt_name, interrupt_status

    try:
        sink.finish(results, out)
    except KeyboardInterrupt as exc:
        click.echo(
            f"fdc: {interrupt_name(exc)} while writing the results; they were written, "
            f"complete, to {out}",
            err=True,
        )
        raise SystemExit(int(interrupt_status(exc))) from None


def plan(loaded, size) -> str:
    """What `--dry-run` reports: the scenario is valid, and the size of its run."""
    from ..simulation.budget import format_bytes

    t = loaded.scenario.time
    who = f"{size.members:,} members × " if size.members > 1 else ""
    return (
        f"{loaded.path}: valid; {who}{size.steps:,} steps of {t.step:g} s, {size.samples:,} "
        f"samples of {size.columns} signals, about {format_bytes(size.bytes)} of memory and "
        f"a results file of about {format_bytes(size.file_bytes)}"
    )


def summary(results, path: Path) -> str:
    """The one-paragraph report printed after a run."""
    m = results.metadata
    members = results.members or 1
    wall = max(m["wall_time"], 1e-9)
    integration = max(m["integration_time"], 1e-9)
    simulated = m["simulated_time"]
    who = f"{members} members, " if members > 1 else ""
    text = (
        f"Simulated {simulated:g} s ({who}{m['steps']} steps of {m['step']:g} s, "
        f"{m['integrator']}, {m['model']} model) in {wall:.3g} s wall time "
        f"(integration {integration:.3g} s: {m['member_steps'] / integration:,.0f} "
        f"member-steps/s, {members * simulated / integration:,.0f}× real time"
        f"{_compiling(m.get('compile_time', 0.0))}). "
        f"Stop: {m['stop_reason']}. Results: {path} "
        f"({'complete' if m['complete'] else 'INCOMPLETE'}, "
        f"{len(results.time)} samples every {m['output_interval']:g} s)."
    )
    import textwrap

    return "\n".join(textwrap.wrap(text, 100))


def _compiling(seconds: float) -> str:
    """'; compiling the kernels 62 s (once)' when the run had to compile them."""
    from ..simulation.compilation import NOTICE_AFTER

    return f"; compiling the kernels {seconds:.3g} s (once)" if seconds > NOTICE_AFTER else ""


def summary_json(results, path: Path, outcomes, failure: FdcError | None) -> None:
    """What `fdc sim --json` prints after a run: the outcome (ok, the exit status a guard stop
    or a failed check gives, their messages), the results file, the run's figures, checks and
    warnings."""
    from .conventions import echo_json

    m = results.metadata
    keys = ("complete", "stop_reason", "simulated_time", "steps", "step", "output_interval",
            "integrator", "model", "wall_time", "integration_time", "member_steps")  # fmt: skip
    echo_json({
        "ok": failure is None,
        "exit_status": 0 if failure is None else int(failure.exit_status),
        "errors": [] if failure is None else failure.messages(),
        "results": str(path), "members": results.members or 1, "samples": len(results.time),
        **{k: m[k] for k in keys if k in m},
        "checks": [o.model_dump() for o in outcomes],
        "warnings": json.loads(m.get("warnings", "[]")),
    })  # fmt: skip


def warn(results) -> None:
    """Each warning of a run (trim; the valid airspeed band and the input limits left, with
    the time of the first exceedance) once, on stderr."""
    for warning in json.loads(results.metadata.get("warnings", "[]")):
        click.echo(f"fdc: warning: {warning}", err=True)


#: the kinds of input file `fdc schema` describes
SCHEMA_KINDS = ("scenario", "campaign", "aircraft")


def json_schema(kind: str) -> dict:
    """The JSON Schema (draft 2020-12) of scenario, campaign or aircraft files, with its `$id`
    (urn:fdc:schema:KIND:1, the version of the file format)."""
    if kind == "scenario":
        from ..formats.scenario_file import scenario_json_schema

        schema = scenario_json_schema()
    elif kind == "campaign":
        from ..batch.campaign_schema import CampaignFile

        schema = CampaignFile.model_json_schema()
    else:
        from ..formats.aircraft_file import AircraftFile

        schema = AircraftFile.model_json_schema()
    head = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": f"urn:fdc:schema:{kind}:1",
        "title": f"fdc {kind}",
    }
    return {**head, **{k: v for k, v in schema.items() if k not in head}}


@click.command()
@click.argument("kind", type=click.Choice(SCHEMA_KINDS), default="scenario")
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="write to a file")
def schema(kind, output):
    """Print the JSON Schema of scenario (default), campaign or aircraft files, for editors
    and validators (docs/cli.md: editor set-up)."""
    from ..formats.files import write_text_atomic

    text = json.dumps(json_schema(kind), indent=2)
    if output:
        from ..formats.outputs import check_output_file

        check_output_file("-o", output)
        write_text_atomic(output, text + "\n")
    else:
        click.echo(text)
