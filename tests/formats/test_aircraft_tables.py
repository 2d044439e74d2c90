"""Tabulated terms, the jet engine and the atmosphere choice in aircraft files: each problem
one message with the file, the line and the field."""

from __future__ import annotations

from pathlib import Path

import pytest

from fdc_cli.formats.aircraft_file import load_aircraft

from .test_aircraft_file import problems

ROOT = Path(__file__).resolve().parents[2]
F16_YAML = (ROOT / "aircraft" / "f16.yaml").read_text()
BEAVER_YAML = (ROOT / "aircraft" / "beaver.yaml").read_text()
CX_ALPHA = "          alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]\n"
CX_ROW = "          - [-0.099, -0.081, -0.081, -0.063, -0.025, 0.044, 0.097, 0.113, 0.145, "


def test_the_f16_file_is_valid():
    aircraft = load_aircraft(ROOT / "aircraft" / "f16.yaml")
    assert aircraft.input_names == ("deltae", "deltaa", "deltar", "deltaf", "throttle")
    assert aircraft.state_names[-1] == "pow"
    assert aircraft.atmosphere == "stevens-lewis"


@pytest.mark.parametrize(
    ("old", "new", "field", "message"),
    [
        (CX_ALPHA, CX_ALPHA.replace("10, 15", "15, 10"),
         "aerodynamics.CX.CX_table.table.axes", "axis 2: points must be strictly increasing"),
        (CX_ROW, CX_ROW.replace("-0.099, ", ""),
         "aerodynamics.CX.CX_table.table.values[0]", "12 entries expected (the points of "
         "alpha_deg), got 11"),
        (CX_ROW, CX_ROW.replace("-0.099", ".nan"),
         "aerodynamics.CX.CX_table.table.values", "finite numbers"),
        (CX_ALPHA, CX_ALPHA.replace("alpha_deg", "gamma_deg"),
         "aerodynamics.CX.CX_table.table.axes.gamma_deg", "unknown table axis 'gamma_deg'"),
        ("        outside: extrapolate\n        values:  # a row per deltae",
         "        values:  # a row per deltae",
         "aerodynamics.CX.CX_table.table.outside", "required field is missing"),
        ("    symmetry: {beta: odd}", "    symmetry: {deltae: odd}",
         "aerodynamics.Cl.Cl_table.table.symmetry.deltae", "not an axis of this table"),
        ("  throttle: [0.0, 1.0]", "  throttle: [0.0, 1.0]\n  n_rpm: [1000, 2000]",
         "limits.n_rpm", "not an input of the jet-power-lag model"),
        ("      unit: lbf", "      unit: kN", "propulsion.engine.thrust.unit", "'N' or 'lbf'"),
        ("        - [1060.0, 635.0, 60.0, -1020.0, -2700.0, -3600.0]",
         "        - [1060.0, 635.0, 60.0, -1020.0, -2700.0]",
         "propulsion.engine.thrust.idle[0]", "6 entries expected (the points of mach), got 5"),
    ],
)  # fmt: skip
def test_bad_tables_and_engines_one_message_each(tmp_path, old, new, field, message):
    assert old in F16_YAML
    text = F16_YAML.replace(old, new, 1)
    (problem,) = problems(tmp_path, text)
    assert problem.file.endswith("bad.yaml")
    assert problem.field.startswith(field), problem
    assert message in problem.message or message in problem.field, problem
    assert problem.line is not None


def test_a_table_in_a_beaver_term(tmp_path):
    """A tabulated term in a Beaver-shaped file: CX0 as a table in alpha, constant -0.03554;
    the derivative is that of the file with the constant term."""
    table = (
        "    CX0:\n      table:\n        axes: {alpha_deg: [-10, 0, 20]}\n"
        "        values: [-0.03554, -0.03554, -0.03554]\n        outside: clamp\n"
    )
    text = BEAVER_YAML.replace("    CX0: -0.03554\n", table)
    path = tmp_path / "tabled.yaml"
    path.write_text(text)
    tabled, beaver = load_aircraft(path), load_aircraft("beaver")
    x = [45.0, 0.1, 0.02, 0.01, 0.02, 0.03, 0.1, 0.1, 0.05, 0.0, 0.0, 1000.0]
    u = [0.01, 0.01, 0.01, 0.0, 1800.0, 20.0]
    assert len(tabled.tables) == 1
    assert tabled.derivatives(x, u).tolist() == pytest.approx(beaver.derivatives(x, u).tolist())


@pytest.mark.parametrize(
    ("old", "new", "field"),
    [
        ("geometry:\n", "atmosphere: stevens-lewis\ngeometry:\n", "atmosphere"),
        (
            "  wing_area: 23.23     # S [m^2]\n",
            "  wing_area: 23.23\n  xcg_ref: 0.3\n",
            "geometry.xcg_ref",
        ),
    ],
)
def test_piston_aircraft_refuse_what_their_equations_lack(tmp_path, old, new, field):
    assert old in BEAVER_YAML
    (problem,) = problems(tmp_path, BEAVER_YAML.replace(old, new, 1))
    assert problem.field == field and "not yet for piston-dpt" in problem.message


def test_fdc_eval_takes_the_f16_with_its_own_signals():
    """`fdc eval -a f16` at a trim: the F-16's states (pow too), inputs (throttle) and the
    outputs its model defines, the derivative that of the model (the trim's: zero)."""
    import json

    from click.testing import CliRunner

    import fdc_cli
    from fdc_cli.cli.main import cli

    point = fdc_cli.trim("f16", speed=150.0)
    sets = [f"--set={n}={v!r}" for n, v in (*point.state.items(), *point.inputs.items())]
    result = CliRunner().invoke(cli, ["eval", "-a", "f16", "--json", *sets])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert list(data["inputs"]) == ["deltae", "deltaa", "deltar", "deltaf", "throttle"]
    assert data["state"]["pow"] == pytest.approx(point.state["pow"], rel=1e-12)
    assert max(abs(v) for k, v in data["derivatives"].items() if k not in
               ("xedot", "yedot")) < 1e-9  # fmt: skip
    assert "dpt" not in data["outputs"] and data["outputs"]["Xp"] > 0


@pytest.mark.parametrize("suffix", ["yaml", "toml"])
def test_a_tabulated_aircraft_written_loads_back_identically(tmp_path, suffix):
    from fdc_cli.formats.aircraft_file import read_aircraft_file
    from fdc_cli.formats.aircraft_writer import dump_aircraft_toml, dump_aircraft_yaml

    spec, _ = read_aircraft_file("f16")
    path = tmp_path / f"f16.{suffix}"
    path.write_text((dump_aircraft_yaml if suffix == "yaml" else dump_aircraft_toml)(spec))
    assert read_aircraft_file(path)[0] == spec
