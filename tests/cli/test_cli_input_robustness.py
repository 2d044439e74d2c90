"""Bad input never ends in a traceback: the hand cases of issue 16 (items 1-3, 11, 13, 15-18
and the minor ones), black-box through the CLI's error funnel. The files are the fuzz
corpus's (tests/fuzz/corpus)."""

from __future__ import annotations

import json
import time
import warnings
from collections import namedtuple
from dataclasses import replace
from pathlib import Path

import pytest

from fdc_cli.formats import files

ROOT = Path(__file__).resolve().parents[2]
DiskUsage = namedtuple("DiskUsage", "total used free")
CORPUS = ROOT / "tests" / "fuzz" / "corpus"


def assert_clean_failure(result, status: int = 2) -> None:
    assert result.code == status, result.err
    assert "Traceback" not in result.err and "internal error" not in result.err
    assert result.err.startswith("fdc: error: ")


@pytest.mark.parametrize(
    ("name", "words"),
    [
        ("scenario-alias-bomb.yaml", "alias bomb"),
        ("scenario-recursive-alias.yaml", "recursive"),
        ("scenario-deep-nesting.yaml", "levels deep"),
        ("scenario-complex-key.yaml", ":3: a key must be a plain name"),
        ("scenario-bad-date.yaml", ":3: description: invalid value '2010-13-45'"),
        ("scenario-piece-type-list.yaml", ":5: inputs.deltae[0]: unknown input type []"),
        ("scenario-tiny-step.yaml", "time.step: 1e-300 s is too small (allowed: 1e-06 s"),
        ("scenario-huge-duration.yaml", "time.duration: 1e+09 s is too long"),
        ("scenario-check-name.yaml", "checks[0].name: must be printable text"),
    ],
)
def test_malformed_scenarios_are_one_clear_message(fdc, name, words):
    started = time.perf_counter()
    result = fdc("sim", CORPUS / name, "--dry-run")
    assert time.perf_counter() - started < 10.0
    assert_clean_failure(result)
    assert str(CORPUS / name) in result.err
    assert words in result.err


def test_escape_sequences_in_messages_never_reach_the_terminal(fdc, tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text('time: {duration: 1}\n"\\e]0;red\\x01": 1\n')
    result = fdc("sim", path, "--dry-run")
    assert_clean_failure(result)
    assert "\x1b" not in result.err and "\x01" not in result.err
    assert "s.yaml:2: \\x1b]0;red\\x01: unknown field" in result.err


@pytest.mark.parametrize(
    ("name", "fields", "estimate"),
    [
        ("scenario-million-members.yaml", ("ensemble.members",), "GiB of memory"),
        ("scenario-long-run.yaml", ("time.duration", "time.step"), "of memory"),
    ],
)
def test_huge_runs_are_refused_before_any_work_and_can_be_confirmed(fdc, name, fields, estimate):
    started = time.perf_counter()
    result = fdc("sim", CORPUS / name, "-o", "/nonexistent/never-written.h5")
    assert time.perf_counter() - started < 10.0
    assert_clean_failure(result)
    assert "the run is too large" in result.err and estimate in result.err
    assert all(field in result.err for field in fields)
    assert "--allow-large" in result.err
    confirmed = fdc("sim", CORPUS / name, "--dry-run", "--allow-large")
    assert confirmed.code == 0 and "valid;" in confirmed.out


def test_a_dry_run_validates_and_reports_the_size(fdc):
    result = fdc("sim", ROOT / "scenarios" / "ensemble-elevator.yaml", "--dry-run")
    assert result.code == 0, result.err
    assert "valid; 50 members × " in result.out and "MiB of memory" in result.out


def test_a_trim_altitude_outside_the_atmosphere_names_the_field_and_exits_2(fdc):
    result = fdc("sim", CORPUS / "scenario-altitude-below-ground.yaml", "--dry-run")
    assert_clean_failure(result)
    assert "scenario-altitude-below-ground.yaml:4: initial.trim.altitude: altitude -300 m" in (
        result.err
    )
    assert "allowed: 0 to 11000 m" in result.err


def test_an_impossible_trim_request_is_2_and_a_failed_trim_is_3(fdc):
    assert fdc("trim", "--speed", "45", "--altitude", "-300").code == 2
    assert fdc("trim", "--speed", "5", "--altitude", "300").code == 3


def test_steep_climbs_fail_without_numpy_warnings(fdc):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning would be an internal error (1)
        result = fdc("trim", "--speed", "45", "--altitude", "300", "--gamma", "75")
    assert_clean_failure(result, 3)
    assert "RuntimeWarning" not in result.err


def test_json_commands_print_json_when_they_fail(fdc):
    failed = fdc("trim", "--speed", "5", "--altitude", "300", "--json")
    assert failed.code == 3
    report = json.loads(failed.out)
    assert report["ok"] is False and report["exit_status"] == 3
    assert "no steady level flight" in report["errors"][0]
    usage = json.loads(fdc("trim", "--altitude", "-300", "--json").out)
    assert usage["exit_status"] == 2 and "atmosphere model" in usage["errors"][0]
    missing = fdc("linearize", "/nonexistent/trim.yaml", "--json")
    assert json.loads(missing.out)["exit_status"] == 2
    unknown_option = fdc("eval", "--jsn", "--json")
    assert json.loads(unknown_option.out)["exit_status"] == 2
    sweep = fdc("trim", "--sweep", "speed=1:3:1", "--json")  # every point fails
    assert sweep.code == 3 and json.loads(sweep.out)["exit_status"] == 3  # one object


def test_linearize_a_trim_file_with_nan_names_the_field(fdc):
    result = fdc("linearize", CORPUS / "trim-nan.yaml")
    assert_clean_failure(result)
    assert "trim-nan.yaml:23: state.V: Input should be a finite number" in result.err


def test_import_fdc_of_a_mat_file_with_nan_names_the_entry(fdc, tmp_path):
    import numpy as np
    import scipy.io

    data = scipy.io.loadmat(str(ROOT / "tests" / "data" / "fdc" / "aircraft.dat"))
    data = {k: v for k, v in data.items() if not k.startswith("__")}
    data["AM"] = np.array(data["AM"], dtype=float)
    data["AM"][1, 2] = np.nan
    scipy.io.savemat(str(tmp_path / "nan.mat"), data, format="4")
    result = fdc("aircraft", "import-fdc", tmp_path / "nan.mat", "-o", tmp_path / "out.yaml")
    assert_clean_failure(result)
    assert "nan.mat: AM[1, 2]: is nan, not a finite number" in result.err
    assert not (tmp_path / "out.yaml").exists()
    data["AM"][1, 2] = 0.0
    data["GM1"] = np.array(data["GM1"], dtype=float)
    data["GM1"].flat[9] = -5.0  # the mass
    scipy.io.savemat(str(tmp_path / "light.mat"), data, format="4")
    result = fdc("aircraft", "import-fdc", tmp_path / "light.mat", "-o", tmp_path / "out.yaml")
    assert_clean_failure(result)
    assert "mass_properties.mass: Input should be greater than 0" in result.err


def test_an_aircraft_without_cz_is_invalid(fdc):
    result = fdc("aircraft", "validate", CORPUS / "aircraft-no-cz.yaml")
    assert_clean_failure(result)
    assert "aerodynamics.CZ: required field is missing" in result.err


def test_aircraft_term_errors_name_the_term_and_its_line(fdc, tmp_path):
    text = (ROOT / "aircraft" / "testplane.yaml").read_text()
    lines = text.splitlines()
    (index,) = [k for k, line in enumerate(lines) if line.strip().startswith("CZa:")]
    lines[index] = "    CZa: {value: -4.8, times: alpha*betadot_b2V}"
    path = tmp_path / "bad.yaml"
    path.write_text("\n".join(lines) + "\n")
    result = fdc("aircraft", "validate", path)
    assert_clean_failure(result)
    assert f"bad.yaml:{index + 1}: aerodynamics.CZ.CZa.times: betadot_b2V may appear" in (
        result.err
    )


def test_campaign_grid_errors_name_the_field_without_pydantic_text(fdc, tmp_path):
    import shutil

    shutil.copytree(ROOT / "scenarios", tmp_path / "scenarios")
    campaign = tmp_path / "scenarios" / "campaigns" / "grid.yaml"
    shutil.copy(CORPUS / "campaign-grid-error.yaml", campaign)
    result = fdc("campaign", "run", campaign, "--dry-run")
    assert_clean_failure(result)
    assert "grid.yaml:4: grid[0]: point 2 (initial.trim.speed=fast): initial.trim.speed:" in (
        result.err
    )
    assert "pydantic" not in result.err and "https://" not in result.err


def test_a_table_file_that_is_not_a_table_is_not_echoed(fdc, tmp_path):
    result = fdc("sim", CORPUS / "scenario-table-passwd.yaml", "--dry-run")
    assert_clean_failure(result)
    assert "inputs.deltae[0].file: table file /etc/passwd: a table is a CSV file" in result.err
    secret = tmp_path / "secret.csv"
    secret.write_text("".join(f"user{k}:x:{k}:{k}:secret words:/home:/bin/sh\n" for k in range(40)))
    scenario = tmp_path / "s.yaml"
    scenario.write_text(
        "time: {duration: 1}\ninputs:\n  deltae:\n    - {type: table, file: secret.csv}\n"
    )
    result = fdc("sim", scenario, "--dry-run")
    assert_clean_failure(result)
    assert "secret" not in result.err.replace(str(secret), "")
    assert "user1" not in result.err
    assert len(result.err.splitlines()) == 6  # five problems, then how many more
    assert "column 1 is not a number" in result.err


def test_a_confirmed_run_that_does_not_fit_is_a_message_not_a_traceback(fdc, monkeypatch, tmp_path):
    from fdc_cli.formats import results_file
    from fdc_cli.simulation import engine

    def no_memory(*args, **kwargs):
        raise MemoryError("Unable to allocate 7.64 TiB")  # as numpy's _ArrayMemoryError

    monkeypatch.setattr(engine, "PreparedRun", no_memory)
    monkeypatch.setattr(results_file, "check_free_space", lambda path, size: None)
    result = fdc("sim", CORPUS / "scenario-long-run.yaml", "--allow-large", "-o", tmp_path / "x.h5")
    warning, error = result.err.split("\n", 1)  # the 78 GiB file is announced first
    assert warning.startswith("fdc: warning: the results file will hold about 78.2 GiB")
    assert_clean_failure(replace(result, err=error))
    assert "out of memory" in result.err and "--dry-run" in result.err
    assert not (tmp_path / "x.h5").exists()


def test_a_run_whose_file_would_not_fit_on_the_disk_is_refused_before_it_starts(
    fdc, monkeypatch, tmp_path
):
    from fdc_cli.simulation import engine

    def never(*args, **kwargs):
        raise AssertionError("the run started")

    monkeypatch.setattr(engine, "PreparedRun", never)
    monkeypatch.setattr(files.shutil, "disk_usage", lambda path: DiskUsage(2**40, 2**40, 2**30))
    result = fdc("sim", CORPUS / "scenario-long-run.yaml", "--allow-large", "-o", tmp_path / "x.h5")
    assert result.code == 2 and "Traceback" not in result.err
    assert "x.h5: cannot be written: about 80,109 MiB needed, 1,024 MiB free" in result.err
    assert list(tmp_path.iterdir()) == []


def test_an_impossible_trim_request_names_its_options(fdc):
    result = fdc("trim", "--altitude", "-300", "--rpm", "9000")
    assert_clean_failure(result)
    assert "--altitude: altitude -300 m is outside the atmosphere model" in result.err
    assert "--rpm: the requested engine-speed n = 9000 rpm is outside its limits" in result.err
    result = fdc("linearize", "--altitude", "12000")
    assert_clean_failure(result)
    assert "--altitude: altitude 12000 m" in result.err


def test_ensemble_variations_of_missing_or_invalid_fields_have_their_lines(fdc, tmp_path):
    path = tmp_path / "vary.yaml"
    path.write_text(
        "initial: {trim: {speed: 45, altitude: 600}}\n"
        "time: {duration: 10, step: 0.01}\n"
        "inputs: {deltae: [{type: block, start: 0, duration: 2, amplitude_deg: 3}]}\n"
        "ensemble:\n"
        "  members: 5\n"
        "  vary:\n"
        "    - {path: 'inputs.deltae[3].amplitude_deg', normal: [3.0, 1.0]}\n"
        "    - {path: initial.trim.sped, uniform: [40.0, 50.0]}\n"
        "    - {path: time.step, uniform: [-1, 0]}\n"
        "    - {path: initial.trim.speed, uniform: [40, 50]}\n"
    )
    result = fdc("sim", path, "--dry-run")
    assert_clean_failure(result)
    lines = result.err.strip().splitlines()
    assert len(lines) == 3, result.err
    assert (
        f"{path}:7: ensemble.vary[0].path: inputs.deltae[3].amplitude_deg: there is no"
        in (lines[0])
    )
    assert (
        ":8: ensemble.vary[1].path: a member with initial.trim.sped = 40 is not a valid"
        in (lines[1])
    )
    assert (
        ":9: ensemble.vary[2].path: a member with time.step = -1 is not a valid scenario: "
        in (lines[2])
    )


def test_a_trim_file_outside_the_model_is_refused_at_its_line(fdc, tmp_path):
    text = (CORPUS / "trim-level.yaml").read_text()
    high = tmp_path / "high.yaml"
    high.write_text(text.replace("  H: 600.0", "  H: 1.0e+300"))
    result = fdc("linearize", high)
    assert_clean_failure(result)
    assert f"{high}:33: state.H: 1e+300 m is outside the atmosphere model" in result.err
    steep = tmp_path / "steep.yaml"
    lines = [
        "  alpha: 1.0e+300" if line.startswith("  alpha:") else line for line in text.splitlines()
    ]
    steep.write_text("\n".join(lines))
    result = fdc("linearize", steep, "--json")
    assert result.code == 2 and "no finite derivatives at this operating point" in result.out


def test_a_metric_named_by_a_list_is_a_validation_error(fdc, tmp_path):
    campaign = tmp_path / "c.yaml"
    campaign.write_text(
        f"scenario: {ROOT / 'scenarios' / 'oloop2-dryden.yaml'}\n"
        "seeds: 2\n"
        "metrics:\n"
        "  - {name: V_min, signal: V, stat: min}\n"
        "  - {name: [V_min], signal: V, stat: max}\n"
    )
    result = fdc("campaign", "run", campaign, "--dry-run", "-o", tmp_path / "out")
    assert_clean_failure(result)
    assert f"{campaign}:5: metrics[1].name: Input should be a valid string" in result.err


def test_a_results_file_with_a_damaged_datatype_is_a_damaged_file(fdc):
    damaged = ROOT / "tests" / "data" / "damaged" / "results-float-datatype.h5"
    result = fdc("results", damaged)
    assert_clean_failure(result)
    assert "damaged results file: Insufficient precision in available types" in result.err
