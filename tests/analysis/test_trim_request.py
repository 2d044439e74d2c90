"""The trim request: one schema and one conversion for scenarios, trim files and `fdc trim`."""

from __future__ import annotations

import math

import pytest
from pydantic import ValidationError

from fdc_cli.analysis import TrimCondition, trim
from fdc_cli.analysis.trim_request import (
    FIELDS,
    TrimRequest,
    condition_from_user,
    user_from_condition,
)
from fdc_cli.errors import InputFileError, UsageError
from fdc_cli.formats.aircraft_file import read_aircraft_file
from fdc_cli.formats.trim_file import read_trim
from fdc_cli.simulation.scenario import Scenario


def test_degrees_become_radians_and_the_rest_passes_through():
    request = TrimRequest(
        speed=50.0, altitude=1000.0, heading_deg=90.0, flaps_deg=10.0, bank_deg=30.0, rpm=2000.0
    )
    c = request.condition()
    assert c.heading == pytest.approx(math.pi / 2, rel=1e-15)
    assert c.bank == pytest.approx(math.pi / 6, rel=1e-15)
    assert c.flaps == pytest.approx(math.pi / 18, rel=1e-15)
    assert (c.speed, c.altitude, c.rpm) == (50.0, 1000.0, 2000.0)
    assert c.speed_type == "true" and c.kind == "coordinated turn"


def test_every_schema_field_has_a_conversion_and_back():
    assert set(TrimRequest.model_fields) == set(FIELDS)
    condition = condition_from_user({"turn_rate_deg_s": 3.0, "gamma_deg": -2.5, "heading_deg": 7})
    assert user_from_condition(condition)["turn_rate_deg_s"] == 3.0
    assert condition_from_user(user_from_condition(condition)) == condition


def test_pull_up_deg_s_is_read_as_pitch_rate_deg_s():
    old = TrimRequest.model_validate({"pull_up_deg_s": 5.0})
    new = TrimRequest.model_validate({"pitch_rate_deg_s": 5.0})
    assert old == new and old.condition().pitch_rate == pytest.approx(math.radians(5.0))
    scenario = Scenario.model_validate(
        {"initial": {"trim": {"pull_up_deg_s": 5.0}}, "time": {"duration": 1.0}}
    )
    assert scenario.initial.trim == new
    with pytest.raises(ValidationError):
        TrimRequest.model_validate({"pull_up_deg_s": 5.0, "pitch_rate_deg_s": 5.0})


def test_a_typed_airspeed_needs_a_speed():
    with pytest.raises(ValidationError, match="needs a speed"):
        TrimRequest(speed_type="indicated")
    with pytest.raises(UsageError, match="needs a speed"):
        TrimCondition(speed_type="indicated")


def test_unset_speed_and_rpm_are_the_aircraft_nominal_values(tmp_path, beaver):
    spec, _ = read_aircraft_file("beaver")
    nominal = spec.nominal.model_copy(update={"airspeed": 50.0, "inputs": {"n": 2000.0}})
    model = spec.model_copy(update={"nominal": nominal}).to_model()
    result = trim(model, TrimRequest(altitude=500.0).condition())
    explicit = trim(model, TrimCondition(speed=50.0, rpm=2000.0, altitude=500.0))
    assert result.x[0] == 50.0 and result.u[4] == 2000.0
    assert result.residual_norm <= 1e-10
    assert (result.x == explicit.x).all() and (result.u == explicit.u).all()
    assert result.condition == explicit.condition  # the trim records what it used


def test_trim_files_with_the_old_name_are_read(tmp_path):
    path = tmp_path / "old.yaml"
    state = ", ".join(f"{n}: 0.0" for n in ("alpha", "beta", "p", "q", "r", "psi", "theta"))
    path.write_text(
        f"state: {{V: 45.0, {state}, phi: 0.0, xe: 0.0, ye: 0.0, H: 0.0}}\n"
        "inputs: {deltae: 0.0, deltaa: 0.0, deltar: 0.0, deltaf: 0.0, n: 1800.0, pz: 20.0}\n"
        "condition: {speed: 45.0, pull_up_deg_s: 2.0}\n"
    )
    assert read_trim(path).condition["pitch_rate"] == pytest.approx(math.radians(2.0))
    path.write_text(path.read_text().replace("speed: 45.0,", "speed: 45.0, turn_rate_deg_s: 3,"))
    with pytest.raises(InputFileError, match=r"condition: .*a turn, a pull-up or a roll"):
        read_trim(path)
