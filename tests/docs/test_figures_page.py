"""docs/plot-and-results.md shows the figures `make docs` draws: each image it names exists,
is a PNG, and every scenario doc_figures draws is shown."""

from __future__ import annotations

import re
from pathlib import Path

from fdc_cli.postprocessing.doc_figures import CAMPAIGN, CAMPAIGN_FIGURES, RUNS

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "docs" / "plot-and-results.md"


def test_every_figure_of_make_docs_is_shown_and_exists():
    images = re.findall(r"!\[[^\]]*\]\(([^)]+\.png)\)", PAGE.read_text())
    expected = {f"figures/{Path(s).stem}-{p}.png" for s, presets in RUNS for p in presets}
    expected |= {f"figures/{CAMPAIGN.stem}-{metric}.png" for metric, _, _ in CAMPAIGN_FIGURES}
    assert set(images) == expected
    for image in images:
        assert (PAGE.parent / image).read_bytes()[:4] == b"\x89PNG", image
    autopilot = {p.stem for p in (ROOT / "scenarios").glob("apilot*.yaml")}
    assert autopilot <= {Path(s).stem for s, _ in RUNS}  # every bundled autopilot scenario
