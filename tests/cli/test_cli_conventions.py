"""The conventions every command shares: one usage-error style with did-you-mean, --json
(one object, also on failure), campaign files in a batch, campaign output in the current
folder, did-you-mean for misspelt fields, one warning path, no negative zeros, schemas."""

from __future__ import annotations

import json
import re
import shutil

import pytest

from ..conftest import ROOT

CAMPAIGNS = ROOT / "scenarios" / "campaigns"
OLOOP2_CAMPAIGN = CAMPAIGNS / "oloop2-monte-carlo.yaml"


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (["sim", "x.yaml", "--durration", "3"],
         "fdc: error: fdc sim: no such option '--durration'; did you mean '--dry-run'?"),
        (["sim", "x.yaml", "--allow-larg"], "did you mean '--allow-large'?"),
        (["simm"], "fdc: error: fdc: no such command 'simm'; did you mean 'sim'?"),
        (["aircraft", "shw"], "fdc aircraft: no such command 'shw'; did you mean 'show'?"),
        (["trim", "--speed", "fast"], "fdc trim: invalid value for '--speed'"),
        (["sim"], "fdc sim: missing argument 'SCENARIO_FILE'"),
    ],
)  # fmt: skip
def test_usage_errors_in_one_style(fdc, args, expected):
    result = fdc(*args)
    assert result.code == 2
    assert expected in result.err
    assert result.err.count("fdc: error:") == 1 and "(see 'fdc" in result.err
    assert "Usage:" not in result.err and "Error:" not in result.err
    assert result.out == ""


def test_usage_error_with_json_is_one_error_object(fdc):
    result = fdc("signals", "--json", "--grup", "states")
    assert result.code == 2
    data = json.loads(result.out)
    assert data["ok"] is False and data["exit_status"] == 2
    assert "no such option '--grup'; did you mean '--group'?" in data["errors"][0]


def test_signals_json_lists_every_signal_with_units(fdc):
    from fdc_cli.model.signals import BY_NAME

    rows = json.loads(fdc("signals", "--json").out)["signals"]
    assert {r["name"] for r in rows} == set(BY_NAME)
    by_name = {r["name"]: r for r in rows}
    assert by_name["alpha"]["units"] == "rad" and by_name["alpha"]["group"] == "states"
    assert by_name["V"]["units"] == "m/s"
    only = json.loads(fdc("signals", "--group", "wind", "--json").out)["signals"]
    assert only and {r["group"] for r in only} == {"wind"}


def test_aircraft_show_and_validate_json(fdc, tmp_path):
    import hashlib

    shown = json.loads(fdc("aircraft", "show", "--json").out)
    beaver = ROOT / "fdc_cli" / "data" / "aircraft" / "beaver.yaml"
    assert shown["name"] == "DHC-2 Beaver"
    assert shown["sha256"] == hashlib.sha256(beaver.read_bytes()).hexdigest()
    assert shown["data"]["geometry"]["chord"] == pytest.approx(1.5875)  # LR-556: cbar
    assert shown["data"]["mass_properties"]["mass"] == pytest.approx(2288.231)
    valid = json.loads(fdc("aircraft", "validate", "beaver", "--json").out)
    assert valid["ok"] is True and valid["exit_status"] == 0
    assert valid["coefficient_terms"] == shown["coefficient_terms"] > 20
    bad = tmp_path / "bad.yaml"
    bad.write_text(beaver.read_text().replace("  chord:", "  cord:", 1))
    failed = fdc("aircraft", "validate", bad, "--json")
    assert failed.code == 2
    data = json.loads(failed.out)  # one object on stdout, though the file has two problems
    assert data["ok"] is False and data["exit_status"] == 2
    assert any("geometry.cord: unknown field; did you mean 'chord'?" in e for e in data["errors"])
    assert re.search(r"bad\.yaml:\d+: geometry\.cord:", failed.err)


def test_campaign_dry_run_json_and_output_in_the_current_folder(fdc, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    data = json.loads(fdc("campaign", "run", OLOOP2_CAMPAIGN, "--dry-run", "--json").out)
    assert data["ok"] is True and data["runs"] == 200 and data["ensembles"] == 1
    assert data["outdir"] == str(tmp_path / "oloop2-monte-carlo-results")
    assert data["items"] == [{"id": "ens-00001", "runs": 200,
                              "output": str(tmp_path / "oloop2-monte-carlo-results" /
                                            "ensembles" / "ens-00001.h5")}]  # fmt: skip
    text = fdc("campaign", "run", OLOOP2_CAMPAIGN, "--dry-run").out
    assert f"results in {tmp_path / 'oloop2-monte-carlo-results'}" in text
    assert not (CAMPAIGNS / "oloop2-monte-carlo-results").exists()


def test_batch_skips_campaign_and_controller_files_with_a_note(fdc, tmp_path):
    folder = tmp_path / "scenarios"
    shutil.copytree(CAMPAIGNS, folder / "campaigns")
    shutil.copytree(ROOT / "scenarios" / "control" / "controllers", folder / "controllers")
    result = fdc("batch", folder, "-o", tmp_path / "out")
    assert result.code == 2
    notes = [line for line in result.err.splitlines() if line.startswith("fdc: note:")]
    assert len(notes) == len(list(CAMPAIGNS.glob("*.yaml"))) + 3
    campaign = folder / "campaigns" / "oloop2-monte-carlo.yaml"
    assert (f"fdc: note: skipping {campaign}: a campaign file, not a scenario; run it with "
            f"`fdc campaign run {campaign}`") in notes  # fmt: skip
    assert any("a controller file" in n and "control.file" in n for n in notes)
    assert "no scenario files to run" in result.err and "time: required" not in result.err


BATCH_SCENARIO = """\
description: two seconds of level flight
initial: {trim: {speed: 45, altitude: 609.6}}
time: {duration: 2, step: 0.01, output_interval: 0.1}
checks:
  - {name: airspeed holds, type: bounds, signal: V, min: 44.95, max: 45.05}
"""


def test_batch_json_is_the_summary_and_says_what_failed(fdc, tmp_path):
    (tmp_path / "ok.yaml").write_text(BATCH_SCENARIO)
    (tmp_path / "tight.yaml").write_text(BATCH_SCENARIO.replace("44.95", "45.01"))
    shutil.copy(OLOOP2_CAMPAIGN, tmp_path / "campaign.yaml")  # skipped with a note
    result = fdc("batch", tmp_path, "-o", tmp_path / "out", "-j", "1", "--json")
    assert result.code == 5
    data = json.loads(result.out)  # the whole of stdout: one JSON object
    assert data["ok"] is False and data["exit_status"] == 5
    assert data["counts"] == {"passed": 1, "failed": 1}
    assert [r["id"] for r in data["runs"]] == ["ok", "tight"]
    assert "1 of 2 runs did not pass: tight (failed)" in data["errors"][0]
    assert "campaign.yaml: a campaign file" in result.err


def test_misspelt_fields_suggest_the_field_meant(fdc, tmp_path):
    scenario = ROOT / "scenarios" / "oloop1-elevator-block.yaml"
    result = fdc("sim", scenario, "--set", "time.durration=10", "--dry-run")
    assert result.code == 2
    assert "time.durration: unknown field; did you mean 'duration'? (from --set)" in result.err
    path = tmp_path / "typo.yaml"
    path.write_text(scenario.read_text().replace("duration: 120", "durration: 120"))
    result = fdc("sim", path, "--dry-run")
    line = next(k for k, t in enumerate(path.read_text().splitlines(), 1) if "durration" in t)
    assert f"typo.yaml:{line}: time.durration: unknown field; did you mean 'duration'?" in (
        result.err
    )
    result = fdc("sim", scenario, "--set", "inputs.deltae[0].amplitud_deg=3", "--dry-run")
    assert "did you mean 'amplitude_deg'" in result.err
    result = fdc("sim", scenario, "--set", "xyzzy=1", "--dry-run")
    assert "xyzzy: unknown field (check the spelling" in result.err  # nothing close: no guess
    campaign = tmp_path / "campaigns" / "c.yaml"
    campaign.parent.mkdir()
    shutil.copytree(ROOT / "scenarios", tmp_path / "scenarios")
    campaign.write_text(
        OLOOP2_CAMPAIGN.read_text()
        .replace("../oloop2-dryden.yaml", "../scenarios/oloop2-dryden.yaml")
        .replace("seeds: 200", "sedes: 200")
    )
    result = fdc("campaign", "run", campaign, "--dry-run")
    assert result.code == 2 and "sedes: unknown field; did you mean 'seeds'" in result.err
    result = fdc("nav", "--ils", "0,0,0", "--runway-heading", "90", "--at", "0,-5000,262",
                 "--set", "glidepath_deg=3")  # fmt: skip
    assert "--ils: glidepath_deg: unknown field; did you mean 'glide_path_deg'?" in result.err


def test_sweep_prints_its_warnings_like_a_single_trim(fdc):
    result = fdc("trim", "--sweep", "speed=30:40:5")
    assert result.code == 0
    single = fdc("trim", "--speed", "30")
    warning = next(w for w in single.err.splitlines() if "valid range" in w)
    assert warning.replace("fdc: warning: ", "fdc: warning: speed = 30: ") in result.err
    assert "speed = 35:" not in result.err  # inside the valid band: no warning
    assert not re.search(r"-0\.0+\b(?![0-9])", result.out)  # (beta of a zero sideslip trim)


def test_sim_from_a_non_equilibrium_trim_file_warns_as_linearize_does(fdc, tmp_path):
    trim_file = tmp_path / "trim.yaml"
    assert fdc("trim", "--speed", "45", "--altitude", "609.6", "-o", trim_file).code == 0
    text = trim_file.read_text()
    alpha = re.search(r"\n  alpha: (\S+)", text)[1]
    trim_file.write_text(text.replace(f"  alpha: {alpha}", "  alpha: 0.2", 1))
    linearized = fdc("linearize", trim_file)
    assert "fdc: warning: the point is not an equilibrium" in linearized.err
    scenario = tmp_path / "hold.yaml"
    scenario.write_text(
        (ROOT / "scenarios" / "ci" / "trim-hold.yaml").read_text()
        .replace("trim: {speed: 45, altitude: 609.6}", "trim_file: trim.yaml")
    )  # fmt: skip
    result = fdc("sim", scenario, "--set", "time.duration=1", "-o", tmp_path / "r.h5", "-q")
    assert "fdc: warning: initial.trim_file trim.yaml: the point is not an equilibrium" in (
        result.err
    )
    good = fdc("trim", "--speed", "45", "--altitude", "609.6", "-o", trim_file)
    assert good.code == 0
    result = fdc("sim", scenario, "--set", "time.duration=1", "-o", tmp_path / "r.h5", "-q")
    assert "equilibrium" not in result.err


@pytest.mark.parametrize(
    ("value", "spec", "text"),
    [(-1e-7, "12.5f", "     0.00000"), (-0.0, "g", "0"), (-0.3, ".0f", "0"),
     (-0.0, "<8.2f", "0.00    "), (-1e-9, ">10.3e", "-1.000e-09"), (-2.5, ".2f", "-2.50"),
     (-0.6, ".0f", "-1"), (float("nan"), "6.1f", "   nan")],
)  # fmt: skip
def test_tables_print_no_negative_zero(value, spec, text):
    from fdc_cli.cli.conventions import fixed

    assert fixed(value, spec) == text


def test_mode_table_of_a_level_trim_has_no_negative_zero(fdc, tmp_path):
    trim_file = tmp_path / "trim.yaml"
    fdc("trim", "-o", trim_file)
    out = fdc("linearize", trim_file).out
    assert "heading" in out and not re.search(r"-0\.0+(?![0-9])", out)


@pytest.mark.parametrize(
    ("kind", "example"),
    [("scenario", ROOT / "scenarios" / "oloop1-elevator-block.yaml"),
     ("campaign", OLOOP2_CAMPAIGN),
     ("aircraft", ROOT / "fdc_cli" / "data" / "aircraft" / "beaver.yaml")],
)  # fmt: skip
def test_schemas_of_every_input_file(fdc, tmp_path, kind, example):
    import yaml

    out = tmp_path / f"{kind}.schema.json"
    assert fdc("schema", kind, "-o", out).code == 0
    schema = json.loads(out.read_text())
    assert schema["$id"] == f"urn:fdc:schema:{kind}:1" and schema["title"] == f"fdc {kind}"
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    data = yaml.safe_load(example.read_text())
    assert set(data) <= set(schema["properties"]) and set(schema.get("required", [])) <= set(data)
    assert schema.get("additionalProperties") is False
    assert json.loads(fdc("schema").out)["$id"] == "urn:fdc:schema:scenario:1"


def test_sim_json_plan_and_summary_one_object_also_when_a_check_fails(fdc, tmp_path):
    scenario = ROOT / "scenarios" / "ci" / "trim-hold.yaml"
    plan = json.loads(fdc("sim", scenario, "--dry-run", "--json").out)
    assert plan["ok"] is True and plan["members"] == 1
    assert plan["steps"] == 6000 and plan["samples"] == 601  # 60 s at 0.01 s, every 0.1 s
    out = tmp_path / "r.h5"
    result = fdc("sim", scenario, "--set", "time.duration=2", "--set", "checks[0].max=44.99",
                 "-o", out, "--json")  # fmt: skip
    assert result.code == 5
    data = json.loads(result.out)  # the whole of stdout
    assert data["ok"] is False and data["exit_status"] == 5
    assert data["errors"] == ["1 of 5 checks failed: airspeed holds: V = 45 m/s at t = 0 s is "
                              "outside [44.95, 44.99] m/s"]  # fmt: skip
    assert data["results"] == str(out) and data["complete"] is True
    assert data["simulated_time"] == 2.0 and data["samples"] == 21
    assert [c["passed"] for c in data["checks"]] == [False, True, True, True, True]


def test_every_json_object_is_strict_and_laid_out_alike(fdc):
    import numpy as np

    from fdc_cli.cli.conventions import json_text

    data = {"nan": float("nan"), "x": np.float64(1.5), "v": np.array([1.0, np.inf]), "p": ROOT}
    text = json_text(data)
    assert json.loads(text) == {"nan": None, "x": 1.5, "v": [1.0, None], "p": str(ROOT)}
    assert text.startswith('{\n  "nan": null,')
    # commands that formatted their own JSON print it in the same layout now, and so does
    # the error object of a failure
    for args in (
        ("eval", "--json"),
        ("nav", "--ils", "0,0,0", "--runway-heading", "90", "--at", "0,-5000,262", "--json"),
        ("signals", "--nope", "--json"),
    ):
        out = fdc(*args).out
        assert out == json_text(json.loads(out)) + "\n", args
