"""Progress inside a campaign's single ensemble work item: the progress line counts the
members' share of the runs as the integrator advances (per chunk), not only at the end."""

from __future__ import annotations

import re
import sys

import pytest

from ..conftest import ROOT
from .test_signals import Fdc

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="pseudo-terminal")

#: 20 points of OLOOP1 that differ only in the trim speed: one 20-member ensemble of
#: 20 x 12 000 steps, two chunks of the integrator (200 000 member-steps each at most)
GRID = f"""\
scenario: {ROOT / "scenarios" / "oloop1-elevator-block.yaml"}
grid:
  - {{path: initial.trim.speed, values: [{", ".join(str(40 + 0.5 * k) for k in range(20))}]}}
"""


def test_campaign_single_ensemble_shows_progress_per_chunk(tmp_path):
    (tmp_path / "grid.yaml").write_text(GRID)
    fdc = Fdc("campaign", "run", "grid.yaml", "-j", "1", cwd=tmp_path)
    fdc.wait_for("20/20 runs")
    assert fdc.process.wait(120) == 0
    lines = re.findall(r"\[([#-]+)\] (\d+)/20 runs \((\d+) %\)", fdc.err)
    assert "1 work items (1 ensembles)" in fdc.process.stdout.read().decode()
    # before the ensemble finished: no run done yet, the bar and the percentage moving
    moving = [(bar, int(pct)) for bar, done, pct in lines if done == "0"]
    assert any(0 < pct < 100 and "#" in bar for bar, pct in moving), fdc.err
    shares = [int(pct) for _, _, pct in lines]
    assert shares == sorted(shares) and shares[-1] == 100
