"""`fdc nav`: signals of one aid at a position, from the command line or a scenario file."""

import json
import math

import pytest

from ..conftest import ROOT


def test_ils_on_the_command_line_json(fdc):
    # 3000 m before the threshold of runway 09, on the centreline, on the 3° glide path
    H = math.hypot(3300.0, 100.0) * math.tan(math.radians(3.0))
    result = fdc("nav", "--ils", "threshold=0,0,0", "--runway-heading", "90",
                 "--at", f"0,-3000,{H}", "--json")  # fmt: skip
    assert result.code == 0, result.err
    data = json.loads(result.out)
    s = data["aids"]["ILS"]["signals"]
    assert data["aids"]["ILS"]["type"] == "ils"
    assert s["xf"] == pytest.approx(-3000.0) and s["yf"] == pytest.approx(0.0, abs=1e-9)
    assert s["i_loc"] == pytest.approx(0.0, abs=1e-9) and s["i_gs"] == pytest.approx(0.0, abs=1e-9)
    assert s["loc_flag"] is False
    assert data["aids"]["ILS"]["units"]["i_gs"] == "uA"


def test_ils_full_scale_in_the_text_report(fdc):
    result = fdc("nav", "--ils", "0,0", "--runway-heading", "0", "--at", "0,107,10")
    assert result.code == 0, result.err
    assert "ILS (ils)" in result.out and "no noise" in result.out
    line = next(x for x in result.out.splitlines() if x.strip().startswith("i_loc "))
    assert float(line.split()[1]) == pytest.approx(150.0, rel=3e-3)


def test_set_changes_the_definition(fdc):
    args = ("nav", "--ils", "0,0", "--at", "-3000,0,157.3", "--json")
    plain = json.loads(fdc(*args).out)["aids"]["ILS"]["signals"]
    errors = json.loads(fdc(*args, "--set", "errors.category=III").out)["aids"]["ILS"]["signals"]
    assert errors["i_gs"] - 1.15 * plain["i_gs"] == pytest.approx(1.15 * -25.0)
    noisy = fdc(*args, "--set", "noise.localizer=agard", "--time", "12", "--seed", "3")
    again = fdc(*args, "--set", "noise.localizer=agard", "--time", "12", "--seed", "3")
    assert json.loads(noisy.out) == json.loads(again.out)
    assert json.loads(noisy.out)["aids"]["ILS"]["signals"]["i_loc"] != plain["i_loc"]


def test_vordme_radial_and_flags(fdc):
    result = fdc("nav", "--vordme", "0,0,0", "--course", "90", "--at", "-1000,-1000,600",
                 "--heading", "45", "--json")  # fmt: skip
    assert result.code == 0, result.err
    s = json.loads(result.out)["aids"]["VORDME"]["signals"]
    assert math.degrees(s["QDR"]) == pytest.approx(225.0)
    assert s["to_flag"] is True and s["cone_flag"] is False
    assert s["dme"] == pytest.approx(math.sqrt(2e6 + 600.0**2))
    overhead = fdc("nav", "--vor", "0,0", "--at", "10,0,600", "--json")
    assert json.loads(overhead.out)["aids"]["VOR"]["signals"]["cone_flag"] is True


def test_scenario_navaids(fdc):
    path = ROOT / "scenarios" / "vor-overflight.yaml"
    result = fdc("nav", "--scenario", path, "--at", "0,3000,600", "--json")
    assert result.code == 0, result.err
    data = json.loads(result.out)
    s = data["aids"]["SPY"]["signals"]
    assert s["to_flag"] is True and s["R_vor"] == pytest.approx(3000.0, abs=50.0)
    assert data["heading_deg"] == pytest.approx(90.0)
    start = fdc("nav", "--scenario", ROOT / "scenarios" / "ils-straight-in.yaml", "--aid",
                "RWY27", "--json")  # fmt: skip
    assert start.code == 0, start.err
    ils = json.loads(start.out)["aids"]
    assert list(ils) == ["RWY27"]
    assert ils["RWY27"]["signals"]["eps_gs"] == pytest.approx(0.0, abs=1e-9)  # on the path
    assert ils["RWY27"]["signals"]["Hf"] == pytest.approx(300.0)


@pytest.mark.parametrize(
    "args, message",
    [
        (("--at", "0,0,0"), "give exactly one of --ils"),
        (("--ils", "0,0", "--vor", "0,0", "--at", "0,0,0"), "(got --ils, --vor)"),
        (("--ils", "0,0"), "--at XE,YE,H"),
        (("--ils", "0,0", "--at", "0,0"), "expected 3 comma-separated numbers"),
        (("--ils", "a,b", "--at", "0,0,0"), "--ils 'a,b': expected 2 to 3"),
        (("--ils", "0,0", "--glide-path", "3", "--at", "0,0,0"), "glide_path_deg must be negative"),
        (("--ils", "0,0", "--set", "errors.category=IV", "--at", "0,0,0"),
         "errors.category: unknown ILS category 'IV'"),
        (("--ils", "0,0", "--set", "localizer_distance=-5", "--at", "0,0,0"),
         "localizer antenna lies beyond the threshold"),
        (("--ils", "0,0", "--set", "glideslope_distnce=5", "--at", "0,0,0"), "unknown field"),
        (("--vor", "0,0", "--aid", "X", "--at", "0,0,0"), "--aid goes with --scenario"),
        (("--scenario", "nonexistent.yaml"), "file not found"),
    ],
)  # fmt: skip
def test_usage_errors_exit_2(fdc, args, message):
    result = fdc("nav", *args)
    assert result.code == 2
    assert message in result.err
    assert "Traceback" not in result.err


def test_bad_scenario_navaids_name_the_field_and_line(fdc, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(
        "time: {duration: 10}\nnavaids:\n  RWY27:\n    type: ils\n"
        "    threshold: {ahead: 5000}\n    runway_heading_deg: 270\n    glide_path_deg: 3\n"
    )
    result = fdc("nav", "--scenario", path)
    assert result.code == 2
    assert f"{path}:3: navaids.RWY27: glide_path_deg must be negative" in result.err
    path.write_text("time: {duration: 10}\n")
    assert "no `navaids:` section" in fdc("nav", "--scenario", path).err
    path.write_text("navaids:\n  V: {type: vor, position: {at: [0, 0]}, course_deg: 0}\n")
    assert fdc("nav", "--scenario", path, "--aid", "W").err.endswith("(defined: V)\n")
