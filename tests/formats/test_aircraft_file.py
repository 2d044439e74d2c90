"""Aircraft data files: loading YAML and TOML, FDC import round trip, and clear errors."""

from pathlib import Path

import numpy as np
import pytest

from fdc_cli.errors import InputFileError
from fdc_cli.formats.aircraft_file import load_aircraft, parse_product, read_aircraft_file
from fdc_cli.formats.aircraft_writer import dump_aircraft_toml, dump_aircraft_yaml
from fdc_cli.formats.fdc_files import import_fdc_aircraft

from ..conftest import FDC_DATA, ROOT

BEAVER_YAML = (ROOT / "aircraft" / "beaver.yaml").read_text()


def random_points(n, seed=1):
    rng = np.random.default_rng(seed)
    deg = np.pi / 180
    low = [30, -5 * deg, -10 * deg, -1, -1, -1, -3, -0.5, -1, -1e3, -1e3, 0]
    high = [60, 15 * deg, 10 * deg, 1, 1, 1, 3, 0.5, 1, 1e3, 1e3, 4000]
    X = rng.uniform(low, high, (n, 12))
    U = rng.uniform([-0.4, -0.3, -0.4, 0, 1500, 10], [0.3, 0.3, 0.4, 0.7, 2300, 36], (n, 6))
    W = rng.uniform(-5, 5, (n, 6))
    return X, U, W


def test_imported_fdc_model_equals_the_data_file(beaver):
    imported = import_fdc_aircraft(FDC_DATA / "aircraft.dat").to_model()
    X, U, W = random_points(500)
    np.testing.assert_allclose(
        imported.derivatives(X, U, W), beaver.derivatives(X, U, W), rtol=1e-12, atol=1e-12
    )
    np.testing.assert_allclose(imported.gm2, beaver.gm2, rtol=1e-14)


@pytest.mark.parametrize("dump", [dump_aircraft_yaml, dump_aircraft_toml])
def test_written_files_load_back_identically(tmp_path, beaver, dump):
    spec, _ = read_aircraft_file("beaver")
    suffix = ".yaml" if dump is dump_aircraft_yaml else ".toml"
    path = tmp_path / f"copy{suffix}"
    path.write_text(dump(spec, "a header"))
    again, _ = read_aircraft_file(path)
    assert again == spec
    X, U, W = random_points(50)
    np.testing.assert_array_equal(
        load_aircraft(path).derivatives(X, U, W), beaver.derivatives(X, U, W)
    )


def test_bundled_names_and_paths(beaver):
    model = load_aircraft(ROOT / "aircraft" / "beaver.yaml")
    assert model.name == beaver.name == "DHC-2 Beaver"
    assert len(model.file_sha256) == 64
    assert load_aircraft("testplane").name.startswith("Testplane")


def test_product_parser():
    assert parse_product("alpha^2*deltaf") == {"alpha": 2, "deltaf": 1}
    assert parse_product(" beta * beta ") == {"beta": 2}
    assert parse_product("1") == {}
    with pytest.raises(ValueError, match="unknown variable 'alfa'"):
        parse_product("alfa")
    with pytest.raises(ValueError, match="cannot read factor"):
        parse_product("alpha**2")


def problems(tmp_path, text, name="bad.yaml"):
    path = tmp_path / name
    path.write_text(text)
    with pytest.raises(InputFileError) as info:
        load_aircraft(path)
    return info.value.problems


def edit(old, new, text=BEAVER_YAML):
    assert old in text
    return text.replace(old, new, 1)


def line_of(text, fragment):
    return next(i for i, line in enumerate(text.splitlines(), 1) if fragment in line)


@pytest.mark.parametrize(
    ("old", "new", "field", "message"),
    [
        ("  Iy: 6928.93", "  Iy: heavy", "mass_properties.Iy", "valid number"),
        ("  mass: 2288.231", "  mass: -2288.231", "mass_properties.mass", "greater than 0"),
        (
            "    CXa: {value: 0.002920, times: alpha}",
            "    CXa: {value: 0.002920, times: alfa}",
            "aerodynamics.CX.CXa.times",
            "unknown variable 'alfa'",
        ),
        ("  span: 14.63 ", "  spam: 14.63 ", "geometry.spam", "unknown field"),
        ("  CZ:\n", "  CQ:\n", "aerodynamics.CQ", "unknown field"),
        (
            "    CXq: {value: -0.6748, times: qc_V}",
            "    CXq: {valu: -0.6748, times: qc_V}",
            "aerodynamics.CX.CXq.valu",
            "unknown field",
        ),
        ("  Jxz: 117.64", "  Jxz: 9000.0", "mass_properties", "not positive definite"),
        ("  Iz: 11158.75", "  Iz: 41158.75", "mass_properties", "triangle inequality"),
        (
            "    Cnb: {value: 0.006719, times: beta}",
            "    Cnb: {value: 0.006719, times: betadot_b2V}",
            "aerodynamics.Cn.Cnb.times",
            "betadot_b2V may appear only",
        ),
        ("  n_rpm: [1500.0, 2300.0]", "  n_rpm: [2300.0, 1500.0]", "limits", "lower limit"),
        ("    d1: 191.18", "    d1: .nan", "propulsion.engine.d1", "finite number"),
        (
            "  altitude_max: 11000.0",
            "  altitude_max: 50000.0",
            "envelope.altitude_max",
            "at most 11000 m in the fdc-troposphere atmosphere",
        ),
        ("  pz_inHg: [10.0, 36.5]", "  pz_inHg: [-10.0, 36.5]", "limits", "must be positive"),
        ("  deltaf_deg: [0.0, 40.0]", "  deltaf_deg: [0.0, 400.0]", "limits", "within ±90°"),
        (
            "  airspeed_guard: [15.0, 90.0]",
            "  airspeed_guard: [40.0, 90.0]",
            "envelope",
            "inside airspeed_guard",
        ),
        (
            "    CYbdot: {value: -0.1600, times: betadot_b2V}",
            "    CYbdot: {value: 30.0, times: betadot_b2V}",
            "aerodynamics.CY.CYbdot.value",
            "not physical",
        ),
    ],
)
def test_invalid_files_give_one_clear_message_per_problem(tmp_path, old, new, field, message):
    text = edit(old, new)
    found = problems(tmp_path, text)
    problem = next(p for p in found if p.field == field)
    others = [p for p in found if p is not problem]
    # a misspelt required field is also a missing one: both are said, nothing else
    assert all("missing" in p.message for p in others), found
    assert len(others) == (1 if "unknown field" in message else 0)
    assert problem.file.endswith("bad.yaml")
    assert problem.field == field
    assert message in problem.message
    if field.count(".") >= 1:  # a leaf field: the line is the one edited
        assert problem.line == line_of(text, new.strip().splitlines()[0])


def test_limits_are_required_and_yaml_12_numbers_accepted(tmp_path):
    text = edit("  pz_inHg: [10.0, 36.5]\n", "")
    (found,) = problems(tmp_path, text)
    assert found.field == "limits.pz_inHg" and "missing" in found.message
    path = tmp_path / "ok.yaml"
    path.write_text(edit("    rho_ref: 1.225", "    rho_ref: 1225e-3"))
    assert load_aircraft(path).engine["rho_ref"] == pytest.approx(1.225)


def test_model_api_rejects_misplaced_betadot_terms(beaver):
    from fdc_cli.model import Aircraft, Term

    terms = [*beaver.terms, Term("Cn", "bad", 1.0, {"betadot_b2V": 1})]
    with pytest.raises(ValueError, match="betadot_b2V may appear only in CY"):
        Aircraft(
            name="x",
            cbar=1.0,
            span=10.0,
            area=15.0,
            mass=1000.0,
            inertia=beaver.inertia,
            terms=terms,
            engine=beaver.engine,
        )


def test_missing_fields_and_several_problems(tmp_path):
    text = edit("  chord: 1.5875        # mean aerodynamic chord cbar [m]\n", "")
    text = edit("  Ix: 5368.39", "  Ix: [1, 2]", text)
    found = problems(tmp_path, text)
    assert {p.field for p in found} == {"geometry.chord", "mass_properties.Ix"}
    assert any("missing" in p.message for p in found)
    assert all(str(p).startswith(str(tmp_path / "bad.yaml") + ":") for p in found)


def test_malformed_yaml_and_toml(tmp_path):
    (found,) = problems(tmp_path, "name: [unclosed\n  geometry: 1\n")
    assert "invalid YAML" in found.message and found.line is not None
    (found,) = problems(tmp_path, "name = \n", "bad.toml")
    assert "invalid TOML" in found.message
    (found,) = problems(tmp_path, "name: a\nname: b\n")
    assert found.message == "duplicate key" and found.line == 2
    (found,) = problems(tmp_path, "- just\n- a list\n")
    assert "mapping" in found.message


def test_missing_and_unknown_files(tmp_path):
    with pytest.raises(InputFileError, match="file not found"):
        load_aircraft(tmp_path / "nope.yaml")
    with pytest.raises(InputFileError, match="bundled: beaver, f16, testplane"):
        load_aircraft("cessna")
    path = tmp_path / "a.json"
    path.write_text("{}")
    with pytest.raises(InputFileError, match="unknown file type"):
        load_aircraft(path)


def test_toml_errors_name_the_field(tmp_path):
    spec, _ = read_aircraft_file("beaver")
    text = dump_aircraft_toml(spec).replace("mass = 2288.231", 'mass = "heavy"')
    (found,) = problems(tmp_path, text, "bad.toml")
    assert found.field == "mass_properties.mass" and found.line is None


def test_fdc_import_rejects_other_mat_files(tmp_path):
    with pytest.raises(InputFileError, match="AM: variable missing"):
        import_fdc_aircraft(FDC_DATA / "test.tri")
    path = Path(tmp_path / "junk.dat")
    path.write_bytes(b"not a mat file at all")
    with pytest.raises(InputFileError, match="not a MATLAB MAT file"):
        import_fdc_aircraft(path)
