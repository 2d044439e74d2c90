"""`fdc batch` (many scenarios in parallel) and `fdc campaign` (variations of one scenario)."""

from __future__ import annotations

from pathlib import Path

import click

from ..errors import ExitStatus, FdcError, UsageError

SCENARIO_SUFFIXES = (".yaml", ".yml", ".toml")


class RunsFailed(FdcError):
    """Some runs of a batch or campaign did not pass; the status is the most serious one."""

    def __init__(self, message: str, status: int):
        super().__init__(message)
        self.exit_status = ExitStatus(status)


def expand_paths(paths: tuple[str, ...]) -> list[Path]:
    """Scenario files from files, folders (recursively) and glob patterns, in order."""
    import glob

    found: list[Path] = []
    for text in paths:
        path = Path(text)
        if any(c in text for c in "*?["):
            matches = sorted(Path(p) for p in glob.glob(text, recursive=True))
            matches = [m for m in matches if m.is_file() and m.suffix in SCENARIO_SUFFIXES]
            if not matches:
                raise UsageError(f"{text}: no scenario files match")
            found += matches
        elif path.is_dir():
            matches = sorted(p for p in path.rglob("*") if p.suffix in SCENARIO_SUFFIXES)
            if not matches:
                raise UsageError(f"{text}: no scenario files (*.yaml, *.yml, *.toml) in the folder")
            found += matches
        elif path.is_file():
            found.append(path)
        else:
            raise UsageError(f"{text}: no such file or folder")
    unique: list[Path] = []
    for path in found:
        if path.resolve() not in {p.resolve() for p in unique}:
            unique.append(path)
    scenarios = [path for path in unique if not _skipped(path)]
    if unique and not scenarios:
        raise UsageError(f"{' '.join(paths)}: no scenario files to run (see the notes above)")
    return scenarios


#: top-level fields that make a file something other than a scenario -> what it is, how used
OTHER_FILES = {
    "grid": ("a campaign file", "run it with `fdc campaign run {path}`"),
    "seeds": ("a campaign file", "run it with `fdc campaign run {path}`"),
    "sample": ("a campaign file", "run it with `fdc campaign run {path}`"),
    "blocks": ("a controller file", "a scenario's `control.file` names it"),
}


def _skipped(path: Path) -> bool:
    """Whether a file is a campaign or controller file, not a scenario: a one-line note on
    stderr says so and how it is used (an unreadable file is the run's problem, not ours)."""
    from ..formats.documents import read_document

    try:
        data = read_document(path).data
    except FdcError:
        return False
    if not isinstance(data, dict) or "time" in data:
        return False
    kind = next((OTHER_FILES[k] for k in OTHER_FILES if k in data), None)
    if kind is None and "scenario" in data:  # a campaign without variations yet
        kind = OTHER_FILES["grid"]
    if kind is None:
        return False
    what, how = kind
    click.echo(f"fdc: note: skipping {path}: {what}, not a scenario; {how.format(path=path)}",
               err=True)  # fmt: skip
    return True


def run_ids(paths: list[Path]) -> list[str]:
    """Unique names of the runs: the file stems, with parent folders where stems repeat."""
    ids = [p.stem for p in paths]
    for depth in range(1, 6):
        repeated = {i for i in ids if ids.count(i) > 1}
        if not repeated:
            break
        ids = [
            "-".join([*p.resolve().parent.parts[-depth:], p.stem]) if i in repeated else i
            for i, p in zip(ids, paths)
        ]
    seen: dict[str, int] = {}
    unique = []
    for i in ids:
        seen[i] = seen.get(i, 0) + 1
        unique.append(i if seen[i] == 1 else f"{i}-{seen[i]}")
    return unique


def _finish(records: list[dict], quiet: bool, what: str, as_json: bool = False,
            info: dict | None = None) -> None:  # fmt: skip
    """Print the table (or, with --json, the summary object) and raise RunsFailed with the
    most serious status when a run did not pass."""
    from ..batch.summary import counts_line, format_table, summary_data
    from ..batch.work import STATUS_CODES, worst_status

    worst = worst_status(records)
    failure = None
    if worst != "passed":
        bad = [r for r in records if r["status"] != "passed"]
        names = ", ".join(f"{r['id']} ({r['status']})" for r in bad[:10])
        more = f" and {len(bad) - 10} more" if len(bad) > 10 else ""
        failure = RunsFailed(f"{len(bad)} of {len(records)} {what} did not pass: {names}{more}",
                             STATUS_CODES[worst])  # fmt: skip
    if as_json:
        from .conventions import echo_json

        status = 0 if failure is None else int(failure.exit_status)
        errors = [] if failure is None else failure.messages()
        echo_json({"ok": failure is None, "exit_status": status, "errors": errors,
                   **summary_data(records, info)})  # fmt: skip
    else:
        if not quiet:
            click.echo(format_table(records))
        click.echo(counts_line(records))
    if failure is not None:
        raise failure


ALLOW_LARGE = (
    "run scenarios whose estimated memory (over half the machine's) or length (over 1e10 "
    "member-steps) is refused otherwise"
)


def _jobs(jobs: int | None) -> int:
    from ..batch.runner import default_jobs

    if jobs is not None and jobs < 1:
        raise UsageError("-j/--jobs must be at least 1")
    return jobs or default_jobs()


@click.command()
@click.argument("paths", nargs=-1, required=True)
@click.option("-j", "--jobs", type=int, help="parallel processes (default: all cores)")
@click.option(
    "-o", "--output", "outdir", type=click.Path(file_okay=False), default="batch-results",
    show_default=True, help="folder for the results files (one per scenario)",
)  # fmt: skip
@click.option("--junit", type=click.Path(dir_okay=False), help="write a JUnit XML report")
@click.option("--report", "report_file", type=click.Path(dir_okay=False),
              help="write one HTML page for the whole batch (runs, checks, figures)")  # fmt: skip
@click.option(
    "--summary", "summary_file", type=click.Path(dir_okay=False),
    help="summary table, .csv, .json or .h5 (default: OUTDIR/summary.csv)",
)  # fmt: skip
@click.option("--set", "overrides", multiple=True, metavar="PATH=VALUE",
              help="override a field of every scenario (repeatable)")  # fmt: skip
@click.option("--scheduler", metavar="URL|FILE",
              help="run on a Dask cluster: tcp://host:8786 or a scheduler file")  # fmt: skip
@click.option("-q", "--quiet", is_flag=True, help="no progress bar and no table")
@click.option("--allow-large", is_flag=True, help=ALLOW_LARGE)
@click.option("--json", "as_json", is_flag=True,
              help="print the summary as JSON (as --summary FILE.json)")  # fmt: skip
def batch(paths, jobs, outdir, junit, report_file, summary_file, overrides, scheduler, quiet,
          allow_large, as_json):  # fmt: skip
    """Run many scenarios (files, folders, glob patterns) in parallel processes.

    Writes one results file per scenario into OUTDIR, a summary (one row per run: scenario,
    status, wall time, checks, key figures) and, with --junit, a JUnit XML report (one test
    case per scenario and per check). A failing or crashing run never stops the batch. Exit
    status: 0 when every run passed, else that of the most serious outcome (1 crash or
    internal error, 2 invalid scenario, 3 trim failure, 4 stopped by a guard, 5 check failed);
    130 on Ctrl-C and 143 on SIGTERM: the workers are stopped and the summary and JUnit report
    are written for every run (those not finished 'interrupted'), marked incomplete.
    """
    from ..batch.runner import BatchProgress, run_items
    from ..batch.summary import write_summary
    from ..batch.work import WorkItem, unfinished_records

    summary_path = Path(summary_file) if summary_file else Path(outdir) / "summary.csv"
    if summary_path.suffix.lower() not in (".csv", ".json", ".h5", ".hdf5"):
        raise UsageError(f"--summary {summary_path}: use a .csv, .json or .h5 name")
    files = expand_paths(paths)
    outdir = Path(outdir)
    items = [
        WorkItem(
            id=run_id,
            scenario=str(path),
            overrides=tuple(overrides),
            output=str(outdir / f"{run_id}.h5"),
            allow_large=allow_large,
        )
        for run_id, path in zip(run_ids(files), files)
    ]
    if report_file and Path(report_file).suffix.lower() not in (".html", ".htm"):
        raise UsageError(f"--report {report_file}: the report is an .html page")
    outputs = {"--summary": summary_path, "--junit": junit, "--report": report_file}
    _check_outputs(outdir, outputs, items, files)
    order = {item.id: k for k, item in enumerate(items)}
    records: list[dict] = []
    progress = BatchProgress(len(items), enabled=not (quiet or as_json))

    def done(item, item_records):
        records.extend(item_records)
        progress.update(item_records, item)

    interrupted = None
    try:
        run_items(
            items, _jobs(jobs), done, scheduler, progress.partial if progress.enabled else None
        )
    except KeyboardInterrupt as exc:  # Ctrl-C or SIGTERM: report the runs that finished
        interrupted = exc
        records.extend(unfinished_records(items, {r["id"] for r in records}))
    finally:
        progress.close()
    records.sort(key=lambda r: order.get(r["id"], len(order)))
    write_summary(records, summary_path, None if interrupted is None else {"complete": False})
    if junit:
        from ..batch.junit import write_junit

        write_junit(records, junit, "fdc batch")
    if report_file:
        _write_report(records, report_file, summary_path, interrupted is None)
    if interrupted is not None:
        _stop_interrupted(interrupted, records, f"summary: {summary_path}")
    _finish(records, quiet, "runs", as_json)


def _write_report(records, path, summary_path, complete: bool) -> None:
    """The batch's HTML page (fdc report)."""
    from ..postprocessing.report import columns_of, summary_page, write_page
    from .plot import figure_style, user_config

    config = user_config()
    with figure_style(config):
        title = f"fdc report: batch of {len(records)} runs"
        page = summary_page(columns_of(records), {"complete": complete}, str(summary_path),
                            deg=config.degrees, title=title)  # fmt: skip
    write_page(page, path)
    click.echo(f"wrote {path}", err=True)


def _check_outputs(outdir: Path, files: dict, items, inputs) -> None:
    """Before anything runs: the output folder and files can be written and none of them is
    an input (UsageError)."""
    from ..formats.outputs import check_output_folder, check_outputs

    check_output_folder("-o", outdir)
    check_outputs(files, inputs)
    runs = {f"-o {outdir} (run {item.id}):": item.output for item in items}
    check_outputs(runs, inputs, writable=False)


def _stop_interrupted(exc: BaseException, records: list[dict], written: str) -> None:
    """Report an interrupted batch or campaign and exit 130 (Ctrl-C) or 143 (SIGTERM)."""
    from ..batch.summary import counts_line
    from ..formats.interrupts import interrupt_name, interrupt_status

    finished = sum(r["status"] != "interrupted" for r in records)
    click.echo(counts_line(records))
    click.echo(
        f"fdc: {interrupt_name(exc)}; {finished} of {len(records)} runs finished; {written} "
        "(marked incomplete)",
        err=True,
    )
    raise SystemExit(int(interrupt_status(exc)))


@click.group()
def campaign():
    """Campaigns: grids, random and Latin-hypercube samples and seeds over a scenario."""


@campaign.command("run")
@click.argument("campaign_file", type=click.Path(dir_okay=False))
@click.option("-j", "--jobs", type=int, help="parallel processes (default: all cores)")
@click.option("-o", "--output", "outdir", type=click.Path(file_okay=False),
              help="results folder (default: CAMPAIGN-results in the current folder)")  # fmt: skip
@click.option("--junit", type=click.Path(dir_okay=False), help="write a JUnit XML report")
@click.option("--scheduler", metavar="URL|FILE",
              help="run on a Dask cluster: tcp://host:8786 or a scheduler file")  # fmt: skip
@click.option("--no-resume", is_flag=True, help="rerun runs whose results already exist")
@click.option("--dry-run", is_flag=True, help="validate and print the plan, run nothing")
@click.option("-q", "--quiet", is_flag=True, help="no progress bar and no table")
@click.option("--allow-large", is_flag=True, help=ALLOW_LARGE)
@click.option("--json", "as_json", is_flag=True,
              help="print the plan (--dry-run) or the summary as JSON")  # fmt: skip
def campaign_run(campaign_file, jobs, outdir, junit, scheduler, no_resume, dry_run, quiet,
                 allow_large, as_json):  # fmt: skip
    """Run a campaign file; write results, summary.csv and summary.h5 into the output folder.

    Rerunning skips the runs whose results exist and were made from the same scenario text,
    checks and metrics (resumable). Exit status as for `fdc batch`.
    """
    import time

    from ..batch.campaign import CampaignInterrupted, plan_campaign, plan_text, run_campaign
    from ..batch.runner import BatchProgress

    started = time.perf_counter()
    plan = plan_campaign(campaign_file, outdir, resume=not no_resume)
    for item in plan.items:
        item.allow_large = allow_large
    if as_json and dry_run:
        from ..batch.campaign import plan_data
        from .conventions import echo_json

        echo_json(plan_data(plan))
        return
    if dry_run or not (quiet or as_json):
        click.echo(plan_text(plan))
    if dry_run:
        return
    _check_outputs(plan.outdir, {"--junit": junit}, plan.items, [plan.path, plan.items[0].scenario]
                   if plan.items else [plan.path])  # fmt: skip
    progress = BatchProgress(len(plan.runs), enabled=not (quiet or as_json))
    interrupted = None
    try:
        records = run_campaign(plan, _jobs(jobs), scheduler, progress)
    except CampaignInterrupted as exc:
        interrupted, records = exc, exc.records
    finally:
        progress.close()
    if junit:
        from ..batch.junit import write_junit

        write_junit(records, junit, f"fdc campaign {plan.path.stem}")
    if interrupted is not None:
        where = f"summary: {plan.outdir / 'summary.csv'}, {plan.outdir / 'summary.h5'}"
        _stop_interrupted(interrupted, records, where)
    resumed = sum(bool(r.get("resumed")) for r in records)
    if as_json:
        info = {"campaign": str(plan.path), "outdir": str(plan.outdir), "resumed": resumed}
        return _finish(records, True, "runs", True, info)
    click.echo(
        f"campaign {plan.path.name}: {len(records)} runs in {time.perf_counter() - started:.2f} s"
        f" ({resumed} resumed from existing results); summary: {plan.outdir / 'summary.csv'}, "
        f"{plan.outdir / 'summary.h5'}"
    )
    _finish(records, True, "runs")


@campaign.command("plot")
@click.argument("summary", type=click.Path(dir_okay=False, exists=True))
@click.argument("metric")
@click.option("--against", metavar="COLUMN", help="scatter against a parameter (param.PATH)")
@click.option("--color", metavar="COLUMN", help="colour the scatter by a second column")
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    help="image file (.png, .pdf, .svg; default: SUMMARY-METRIC.png)",
)
@click.option("--bins", type=int, default=30, show_default=True, help="histogram bins")
def campaign_plot(summary, metric, against, color, output, bins):
    """Histogram of a metric of a campaign summary (.h5 or .csv), or a scatter against a
    parameter with --against (the same figure as `fdc plot SUMMARY METRIC`)."""
    from .plot import plot_summary

    plot_summary(summary, metric, against, color, output, bins)
