"""`fdc warmup` compiles one scenario per kind of compiled run (batch/warmup.py)."""

from __future__ import annotations

from fdc_cli.batch.warmup import bundled_scenarios, kinds

from ..conftest import ROOT

PLAIN = ROOT / "scenarios" / "oloop1-elevator-block.yaml"
TURBULENT = ROOT / "scenarios" / "oloop2-dryden.yaml"
AUTOPILOT = ROOT / "scenarios" / "apilot1-pah.yaml"


def test_runs_of_the_same_compiled_types_are_one_kind():
    found, skipped = kinds([PLAIN, TURBULENT, PLAIN])
    assert skipped == []
    # turbulence is data (its noise arrays are always there), not another compiled loop
    assert [(k.name, k.scenario) for k in found] == [("plain", PLAIN)]


def test_the_autopilot_is_another_kind():
    found, _ = kinds([PLAIN, AUTOPILOT])
    assert [k.name for k in found] == ["plain", "autopilot"]


def test_the_bundled_scenarios_are_found_and_a_broken_one_is_skipped(tmp_path):
    bundled = bundled_scenarios(ROOT)
    assert PLAIN in bundled and ROOT / "scenarios" / "control" / "yaw-damper.yaml" in bundled
    broken = tmp_path / "broken.yaml"
    broken.write_text("time: {duration: -1}\n")
    found, skipped = kinds([broken, PLAIN])
    assert len(found) == 1 and len(skipped) == 1 and skipped[0].startswith(f"{broken}: skipped")


def test_fdc_warmup_of_a_scenario_reports_its_kind(fdc):
    result = fdc("warmup", "-j", "1", PLAIN)
    assert result.code == 0, result.err
    assert "compiling the kernels of 1 scenario (1 process)" in result.err
    assert "plain: " in result.err and "(oloop1-elevator-block.yaml)" in result.err
    assert "warm-up done in" in result.err
