"""The `inputs` section of aircraft files: the model's input vector, declared and checked."""

import pytest

from fdc_cli import simulate
from fdc_cli.errors import InputFileError, UsageError
from fdc_cli.formats.aircraft_file import load_aircraft, read_aircraft_file
from fdc_cli.formats.aircraft_writer import dump_aircraft_yaml
from fdc_cli.model.aircraft import model_inputs
from fdc_cli.model.propulsion import PROPULSION_MODELS
from fdc_cli.model.signals import CONTROL_SURFACES, Signal

from ..conftest import ROOT

BEAVER_YAML = (ROOT / "aircraft" / "beaver.yaml").read_text()
SECTION = "  n: {units: rpm, description: engine speed}"


def _load_edited(tmp_path, old: str, new: str):
    assert old in BEAVER_YAML
    path = tmp_path / "edited.yaml"
    path.write_text(BEAVER_YAML.replace(old, new))
    return load_aircraft(path)


def test_the_beaver_declares_its_surfaces_then_its_engine_inputs(beaver):
    assert beaver.input_names == ("deltae", "deltaa", "deltar", "deltaf", "n", "pz")
    assert [s.units for s in beaver.inputs] == ["rad"] * 4 + ["rpm", "inHg"]
    # the piston engine's inputs are the engine model's, after the control surfaces
    assert beaver.inputs[4:] == PROPULSION_MODELS["piston-dpt"].inputs
    assert beaver.state_names[:3] == ("V", "alpha", "beta") and len(beaver.states) == 12


def test_without_the_section_the_model_s_own_inputs(testplane):
    assert testplane.inputs == CONTROL_SURFACES + PROPULSION_MODELS["piston-dpt"].inputs


def test_inputs_in_another_order_are_an_error_naming_the_section(tmp_path):
    lines = BEAVER_YAML.splitlines(keepends=True)
    n = next(i for i, line in enumerate(lines) if line.startswith("  n: {units: rpm"))
    assert lines[n + 1].startswith("  pz: {units: inHg")
    lines[n], lines[n + 1] = lines[n + 1], lines[n]  # pz before n
    path = tmp_path / "edited.yaml"
    path.write_text("".join(lines))
    with pytest.raises(InputFileError) as info:
        load_aircraft(path)
    message = str(info.value)
    assert "edited.yaml" in message and "inputs:" in message
    assert "deltae, deltaa, deltar, deltaf, n, pz, in this order" in message
    assert "got deltae, deltaa, deltar, deltaf, pz, n" in message
    (problem,) = info.value.problems  # at the section, with its line
    assert problem.field == "inputs"
    assert problem.line == 1 + next(i for i, line in enumerate(lines) if line.startswith("inputs:"))


def test_inputs_in_other_units_are_an_error(tmp_path):
    with pytest.raises(InputFileError, match="input n: units 'rpm'"):
        _load_edited(tmp_path, SECTION, "  n: {units: rps, description: engine speed}")


def test_an_unknown_field_of_an_input_is_an_error(tmp_path):
    with pytest.raises(InputFileError, match=r"inputs\.n\.unit"):
        _load_edited(tmp_path, SECTION, "  n: {unit: rpm}")


def test_the_model_refuses_inputs_its_equations_do_not_take():
    with pytest.raises(ValueError, match="in this order"):
        model_inputs("piston-dpt", CONTROL_SURFACES)
    throttle = (*CONTROL_SURFACES, Signal("throttle", "1", ""), Signal("pz", "inHg", ""))
    with pytest.raises(ValueError, match="got deltae, deltaa, deltar, deltaf, throttle, pz"):
        model_inputs("piston-dpt", throttle)


def test_the_section_survives_writing_and_reading(tmp_path):
    spec, _ = read_aircraft_file("beaver")
    path = tmp_path / "copy.yaml"
    path.write_text(dump_aircraft_yaml(spec))
    assert read_aircraft_file(path)[0].inputs == spec.inputs


def test_recorded_inputs_carry_the_aircraft_s_own_descriptions(tmp_path):
    aircraft = _load_edited(tmp_path, SECTION, "  n: {units: rpm, description: propeller speed}")
    results = simulate(
        {"initial": {"state": {"H": 1000}}, "time": {"duration": 0.1, "step": 0.01}},
        aircraft=aircraft,
    )
    assert results.descriptions["inputs"]["n"] == "propeller speed"
    assert results.units["inputs"]["n"] == "rpm"
    assert results["n"][0] == aircraft.nominal.input("n")


def test_the_simulation_refuses_an_aircraft_with_other_states(beaver):
    from fdc_cli.formats.resources import resolve_resources
    from fdc_cli.simulation.run import PreparedRun
    from fdc_cli.simulation.scenario import Scenario

    class WithLags:  # an aircraft whose propulsion model had two states of its own
        name = "lagged"
        state_names = (*beaver.state_names, "P_lag", "T_lag")
        input_names = beaver.input_names

    scenario = Scenario.model_validate({"time": {"duration": 1}})
    with pytest.raises(UsageError, match="lagged: the simulation flies aircraft whose states"):
        PreparedRun(scenario, resolve_resources(scenario, aircraft=WithLags()))
