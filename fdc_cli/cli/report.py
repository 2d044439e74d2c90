"""`fdc report`: one self-contained HTML page of a run, a batch or a campaign."""

from __future__ import annotations

from pathlib import Path

import click

from ..errors import UsageError


@click.command("report")
@click.argument("source", type=click.Path(dir_okay=False))
@click.option(
    "-o", "--output", type=click.Path(dir_okay=False),
    help="the HTML page (default: SOURCE name with .html in the current folder)",
)  # fmt: skip
@click.option("--deg", is_flag=True, help="angles in degrees (the default; see --rad)")
@click.option("--rad", is_flag=True, help="angles in rad, rad/s")
def report(source, output, deg, rad):
    """Write one self-contained HTML page (figures embedded) for a results file of `fdc sim`,
    or for the summary (.h5, .csv) of `fdc batch` or `fdc campaign run`.

    A run's page: metadata, the trim, the checks (pass/fail), the autopilot's mode changes,
    warnings, the figures of the run and the scenario text. A batch or campaign page: the
    outcome of every run and check, the metrics' histograms and scatters, and the campaign
    file. The page needs nothing else to be read: publish it as a CI artifact.
    """
    from ..postprocessing import report as pages
    from .plot import angles_in_degrees, figure_style, read_plotted, user_config

    config = user_config()
    degrees = angles_in_degrees(deg, rad, config)
    path = Path(source)
    if not path.is_file():
        raise UsageError(f"{source}: no such file")
    output = Path(output) if output else Path(path.stem + ".html")
    if output.suffix.lower() not in (".html", ".htm"):
        raise UsageError(f"-o {output}: the report is an .html page")
    from ..formats.outputs import check_outputs

    check_outputs({"-o": output}, [source])
    with figure_style(config):
        results, summary = read_plotted(source)
        if summary is not None:
            page = pages.summary_page(*summary, str(source), deg=degrees)
        else:
            page = pages.run_page(results, str(source), deg=degrees)
    pages.write_page(page, output)
    click.echo(f"wrote {output}")
