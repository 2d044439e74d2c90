"""The `nominal` section of aircraft files: values, defaults, errors with file and line."""

import numpy as np
import pytest

from fdc_cli.errors import InputFileError
from fdc_cli.formats.aircraft_file import load_aircraft, read_aircraft_file
from fdc_cli.formats.aircraft_writer import dump_aircraft_yaml
from fdc_cli.formats.fdc_files import import_fdc_aircraft
from fdc_cli.model.signals import INPUT_NAMES

from ..conftest import FDC_DATA, ROOT

BEAVER_YAML = (ROOT / "aircraft" / "beaver.yaml").read_text()
SECTION = "  inputs: {n: 1800.0, pz: 20.0}"


def test_beaver_nominal_point_is_45_m_s_1800_rpm_20_inch_hg(beaver):
    assert beaver.nominal.airspeed == 45.0
    expected = dict.fromkeys(INPUT_NAMES, 0.0) | {"n": 1800.0, "pz": 20.0}
    np.testing.assert_array_equal(beaver.nominal.input_vector(), list(expected.values()))


def test_without_the_section_the_centre_of_the_band_and_of_limits_excluding_zero(testplane):
    # testplane.yaml: airspeed_valid [30, 60], n_rpm [1200, 2700], pz_inHg [10, 30],
    # deltaf_deg [0, 30] (contains 0), no nominal section
    nominal = testplane.nominal
    assert nominal.airspeed == 45.0
    assert nominal.input("n") == 1950.0 and nominal.input("pz") == 20.0
    assert nominal.input("deltaf") == 0.0 and nominal.input("deltae") == 0.0


def test_the_fdc_import_writes_the_beaver_nominal_point(beaver):
    spec = import_fdc_aircraft(FDC_DATA / "aircraft.dat")
    nominal = spec.to_model().nominal
    assert nominal == beaver.nominal


def test_the_section_survives_writing_and_reading(tmp_path):
    spec, _ = read_aircraft_file("beaver")
    path = tmp_path / "copy.yaml"
    path.write_text(dump_aircraft_yaml(spec))
    assert read_aircraft_file(path)[0].nominal == spec.nominal


def problems_of(tmp_path, text):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(InputFileError) as info:
        load_aircraft(path)
    return info.value.problems


def line_of(text, fragment):
    return next(i for i, line in enumerate(text.splitlines(), 1) if fragment in line)


@pytest.mark.parametrize(
    ("new", "field", "message"),
    [
        ("  inputs: {n: 2500.0, pz: 20.0}", "nominal.inputs.n", "outside its limits [1500, 2300]"),
        ("  inputs: {n: 1800.0}", "nominal.inputs.pz", "0 (not given: 0) lies outside"),
        ("  inputs: {n: 1800.0, pz: 20.0, thrust: 1.0}", "nominal.inputs.thrust", "unknown input"),
    ],
)
def test_bad_nominal_inputs_name_field_and_line(tmp_path, new, field, message):
    text = BEAVER_YAML.replace(SECTION, new)
    (problem,) = problems_of(tmp_path, text)
    assert problem.field == field and message in problem.message
    assert problem.line == line_of(text, new.strip())


def test_nominal_airspeed_must_be_in_the_valid_band(tmp_path):
    text = BEAVER_YAML.replace("  airspeed: 45.0 ", "  airspeed: 70.0 ")
    (problem,) = problems_of(tmp_path, text)
    assert problem.field == "nominal.airspeed" and "airspeed_valid [35, 55]" in problem.message
    assert problem.line == line_of(text, "airspeed: 70.0")
