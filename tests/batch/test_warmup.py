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


def test_fdc_warmup_of_a_scenario_reports_its_kind_then_is_done(fdc, tmp_path):
    scenario = tmp_path / "oloop1.yaml"  # a new file: not warmed up before
    scenario.write_text(PLAIN.read_text())
    result = fdc("warmup", "-j", "1", scenario)
    assert result.code == 0, result.err
    assert "compiling the kernels of 1 scenario (1 process)" in result.err
    assert "plain: " in result.err and "(oloop1.yaml)" in result.err
    assert "warm-up done in" in result.err
    again = fdc("warmup", "-j", "1", scenario)
    assert again.code == 0 and "already compiled for these scenarios" in again.err
    assert "plain: " not in again.err


def test_the_longest_compile_goes_first(monkeypatch):
    from fdc_cli.batch import warmup
    from fdc_cli.simulation import compilation

    guesses = compilation.FIRST_ESTIMATES  # of the kinds never compiled here: less than
    known = min(guesses["autopilot"], guesses["control laws"]) - 1.0  # plain's known time
    monkeypatch.setattr(compilation, "compile_times", lambda: {"plain": known})
    plain = warmup.Kind("plain", "", PLAIN)
    control = warmup.Kind("control laws", "", PLAIN)
    autopilot = warmup.Kind("autopilot", "", PLAIN)
    order = sorted([plain, autopilot, control], key=warmup._expected_seconds, reverse=True)
    assert [k.name for k in order] == ["control laws", "autopilot", "plain"]


def test_kinds_are_told_from_the_validated_scenario_without_preparing_it(monkeypatch):
    from fdc_cli.simulation import run

    def refuse(*args, **kwargs):
        raise AssertionError("a scenario was prepared (trimmed) to classify it")

    monkeypatch.setattr(run.PreparedRun, "__init__", refuse)
    control = ROOT / "scenarios" / "control" / "yaw-damper.yaml"
    found, skipped = kinds([PLAIN, AUTOPILOT, TURBULENT, control])
    assert skipped == []
    assert [(k.name, k.scenario, k.alternatives) for k in found] == [
        ("plain", PLAIN, (TURBULENT,)),  # the next of its kind, should the first not prepare
        ("autopilot", AUTOPILOT, ()),
        ("control laws", control, ()),
    ]


def test_a_warm_server_loads_the_kinds_only_once_warmed_up(monkeypatch, tmp_path):
    """load_warmed_kinds (fdc server) loads the serial kernels of each kind of the bundled
    scenarios after `fdc warmup` of them, and nothing before (it would compile for minutes);
    the compile announcements stay on for the commands the server forks."""
    from fdc_cli.batch import warmup
    from fdc_cli.simulation import compilation

    chosen = [tmp_path / "oloop1.yaml", tmp_path / "alh.yaml"]
    chosen[0].write_text((ROOT / "scenarios" / "oloop1-elevator-block.yaml").read_text())
    chosen[1].write_text((ROOT / "scenarios" / "apilot1-alh.yaml").read_text())
    monkeypatch.setattr(warmup, "bundled_scenarios", lambda root=None: chosen)
    assert warmup.load_warmed_kinds() == 0  # these copies were never warmed up
    warmup.warm_up(chosen)
    notify = compilation.notify
    assert warmup.load_warmed_kinds() == 2  # plain, autopilot
    assert compilation.notify is notify
