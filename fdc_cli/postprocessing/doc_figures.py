"""The figures of docs/plot-and-results.md (`make docs`): the bundled autopilot scenarios,
FDC's OLOOP1 and a campaign, simulated and drawn as `fdc plot` draws them.

    python -m fdc_cli.postprocessing.doc_figures docs/figures

The results files are written to a temporary folder; only the PNG images are kept.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
DPI = 80

#: (scenario, presets drawn); every bundled autopilot scenario and OLOOP1
RUNS = (
    ("apilot1-pah.yaml", ("autopilot",)),
    ("apilot1-alh.yaml", ("autopilot",)),
    ("apilot1-als.yaml", ("autopilot",)),
    ("apilot1-rah.yaml", ("autopilot",)),
    ("apilot1-hh.yaml", ("autopilot",)),
    ("apilot2-vor-nav.yaml", ("autopilot",)),
    ("apilot2-ils-approach.yaml", ("autopilot", "approach")),
    ("apilot3-ils-approach.yaml", ("autopilot", "approach")),
    ("apilot-go-around.yaml", ("autopilot", "approach")),
    ("oloop1-elevator-block.yaml", ("fdc",)),
)
CAMPAIGN = SCENARIOS / "campaigns" / "compare-pitch-designs.yaml"
#: (metric, against, colour) of the campaign figures
CAMPAIGN_FIGURES = (
    ("theta_error_min_deg", None, None),
    ("elevator_max_deg", "param.initial.trim.speed", "param.control.file"),
)


def _simulate(scenario: Path, path: Path):
    from ..formats.hdf5_results import write_results
    from ..formats.scenario_file import read_scenario
    from ..simulation.engine import simulate

    loaded = read_scenario(scenario, [])
    results = simulate(loaded.scenario, loaded.resources, scenario_text=loaded.text,
                       scenario_file=str(scenario.relative_to(ROOT)))  # fmt: skip
    write_results(results, path)
    return path


def run_figures(outdir: Path, work: Path) -> list[Path]:
    """The preset figures of every run of RUNS, as `fdc plot --preset P` draws them."""
    from . import plots

    written = []
    for scenario, presets in RUNS:
        path = _simulate(SCENARIOS / scenario, work / Path(scenario).with_suffix(".h5").name)
        run = plots.Run.from_path(path)
        for preset in presets:
            image = outdir / f"{Path(scenario).stem}-{preset}.png"
            plots.save_figures(plots.figure_grid(run, preset, deg=True), image, dpi=DPI)
            written.append(image)
    return written


def campaign_figures(outdir: Path, work: Path) -> list[Path]:
    """The campaign's summary figures, as `fdc campaign plot` draws them."""
    from ..batch.campaign import plan_campaign, run_campaign
    from ..batch.summary import read_summary_h5
    from .campaign_plots import campaign_figure
    from .figure_files import save_figures

    plan = plan_campaign(CAMPAIGN, work / "campaign", resume=False)
    run_campaign(plan, 2)
    columns, attrs = read_summary_h5(plan.outdir / "summary.h5")
    written = []
    for metric, against, color in CAMPAIGN_FIGURES:
        figure = campaign_figure(columns, metric, against, color=color, attrs=attrs)
        image = outdir / f"{CAMPAIGN.stem}-{metric}.png"
        save_figures(figure, image, dpi=DPI)
        written.append(image)
    return written


def main(argv: list[str]) -> int:
    outdir = Path(argv[0] if argv else "docs/figures")
    outdir.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    with tempfile.TemporaryDirectory() as work:
        written = run_figures(outdir, Path(work)) + campaign_figures(outdir, Path(work))
    for path in written:
        print(f"wrote {path}")
    print(f"{len(written)} figures in {time.perf_counter() - started:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
