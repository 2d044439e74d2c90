"""The `navaids:` section: placements resolved from the initial state, and clear messages."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import ValidationError

from fdc_cli.errors import UsageError
from fdc_cli.navigation import NavaidsSection, encode_navaids, ils, vor
from fdc_cli.navigation.layout import DME_H, DME_X, DME_Y, ILS_PSI, ILS_X, ILS_Y, VOR_X, VOR_Y
from fdc_cli.navigation.signals import initial_track

from .conftest import DEG, NM, encode

X0 = np.zeros(12)
X0[[0, 6, 9, 10, 11]] = 45.0, math.radians(270.0), 1000.0, -500.0, 300.0


def _ils(**fields):
    d = {"type": "ils", "threshold": {"at": [0.0, 0.0]}, "runway_heading_deg": 270.0}
    d.update(fields)
    return d


def test_threshold_placements():
    e = encode({"A": _ils(threshold={"at": [10.0, 20.0]})}, X0)
    assert e.row("A")[[ILS_X, ILS_Y]].tolist() == [10.0, 20.0]
    e = encode({"A": _ils(threshold={"relative": [10.0, 20.0]})}, X0)
    assert e.row("A")[[ILS_X, ILS_Y]].tolist() == [1010.0, -480.0]
    # D ahead on the extended centreline: the aircraft at xf = -D, yf = 0
    e = encode({"A": _ils(threshold={"ahead": 8000.0})}, X0)
    assert e.row("A")[[ILS_X, ILS_Y]] == pytest.approx([1000.0, -8500.0])
    s = ils(X0[9], X0[10], X0[11], e.row("A"))
    assert s["xf"] == pytest.approx(-8000.0) and s["yf"] == pytest.approx(0.0, abs=1e-9)
    # ... or beside it; in NM
    e = encode({"A": _ils(threshold={"ahead_nm": 4.0, "aircraft_offset": -600.0})}, X0)
    s = ils(X0[9], X0[10], X0[11], e.row("A"))
    assert s["xf"] == pytest.approx(-4 * NM) and s["yf"] == pytest.approx(-600.0)


def test_on_glide_path_placement():
    for offset in (0.0, 250.0):
        threshold = {"on_glide_path": True, "aircraft_offset": offset}
        e = encode({"A": _ils(threshold=threshold, elevation=20.0)}, X0)
        s = ils(X0[9], X0[10], X0[11], e.row("A"))
        assert s["eps_gs"] == pytest.approx(0.0, abs=1e-12)
        assert s["yf"] == pytest.approx(offset)
        assert s["Hf"] == pytest.approx(280.0)
    low = X0.copy()
    low[11] = 10.0
    with pytest.raises(UsageError, match=r"navaids\.A\.threshold\.on_glide_path: .* too low"):
        encode({"A": _ils(threshold={"on_glide_path": True}, elevation=20.0)}, low)


def test_runway_heading_defaults_to_the_initial_ground_track():
    x0 = X0.copy()
    x0[2] = 2.0 * DEG  # sideslip: the track is heading + beta in level flight
    e = encode({"A": _ils(runway_heading_deg=None, threshold={"ahead": 5000.0})}, x0)
    assert e.row("A")[ILS_PSI] == pytest.approx(initial_track(x0))
    assert math.degrees(initial_track(x0)) == pytest.approx(272.0 - 360.0)


def test_station_placements_and_colocation():
    section = {
        "V": {"type": "vor", "position": {"ahead": 6000.0, "right": 100.0}, "course_deg": 90.0},
        "W": {"type": "vordme", "position": {"relative": [0.0, 50.0]}, "course_deg": 0.0},
        "D1": {"type": "dme", "colocated_with": "V"},
        "D2": {"type": "dme", "colocated_with": "RWY", "ils_antenna": "glideslope"},
        "D3": {"type": "dme", "colocated_with": "RWY", "ils_antenna": "localizer"},
        "RWY": _ils(threshold={"at": [0.0, 0.0]}, runway_heading_deg=90.0, elevation_ft=100.0),
    }
    e = encode(section, X0)
    # heading 270 (west): 6000 m ahead is west, right of it is north
    assert e.row("V")[[VOR_X, VOR_Y]] == pytest.approx([1100.0, -6500.0])
    assert e.row("W")[[VOR_X, VOR_Y, DME_X, DME_Y]] == pytest.approx([1000, -450, 1000, -450])
    assert e.row("D1")[[DME_X, DME_Y]] == pytest.approx([1100.0, -6500.0])
    # runway heading 090: the glideslope antenna 300 m east, 100 m left (north)
    assert e.row("D2")[[DME_X, DME_Y, DME_H]] == pytest.approx([100.0, 300.0, 30.48])
    assert e.row("D3")[[DME_X, DME_Y]] == pytest.approx([0.0, 2200.0])
    assert e.names == ("V", "W", "D1", "D2", "D3", "RWY")
    assert e.kinds == ("vor", "vordme", "dme", "dme", "dme", "ils")


def test_vor_ahead_is_overflown():
    e = encode({"V": {"type": "vor", "position": {"ahead_nm": 2.0}, "course_deg": 270.0}}, X0)
    s = vor(X0[9], X0[10], X0[11], X0[6], e.row("V"))
    assert s["R_vor"] == pytest.approx(2 * NM)
    assert math.degrees(s["QDR"]) == pytest.approx(90.0) and s["to_flag"]


def test_encode_needs_the_initial_state():
    with pytest.raises(ValueError, match="12-element"):
        encode_navaids(NavaidsSection.model_validate({}), np.zeros(3))
    assert len(encode_navaids(NavaidsSection.model_validate(None), X0)) == 0


def _message(definitions) -> str:
    with pytest.raises(ValidationError) as info:
        NavaidsSection.model_validate(definitions)
    return str(info.value)


@pytest.mark.parametrize(
    "fields, message",
    [
        ({"glide_path_deg": 3.0}, "glide_path_deg must be negative (a descending path"),
        ({"glide_path_deg": -20.0}, "steeper than -15"),
        ({"errors": {"category": "IV"}}, "unknown ILS category 'IV' (allowed: I, II, III)"),
        ({"errors": {"category": 4}}, "unknown ILS category 4"),
        ({"errors": {}}, "Field required"),
        ({"errors": {"category": "II", "sensitivity_percent": 150.0}}, "less than or equal to 100"),
        ({"localizer_distance": -300.0}, "localizer antenna lies beyond the threshold"),
        ({"glideslope_distance": -50.0}, "glideslope antenna beyond the threshold"),
        ({"glideslope_distance": 2500.0}, "before the localizer antenna"),
        ({"threshold": {}}, "give exactly one of at, relative, ahead, ahead_nm, on_glide_path"),
        ({"threshold": {"at": [0.0, 0.0], "ahead": 100.0}}, "(got at, ahead)"),
        ({"threshold": {"at": [0.0, 0.0], "aircraft_offset": 5.0}}, "`aircraft_offset` goes"),
        ({"elevation": 1.0, "elevation_ft": 3.0}, "at most one of elevation, elevation_ft"),
        ({"noise": {"localizer": "gauss"}}, "'none', 'agard' or 'nasa'"),
        ({"runway_heading_deg": "90"}, "valid number"),
        ({"glidepath_deg": -3.0}, "Extra inputs are not permitted"),
    ],
)
def test_bad_ils_definitions_give_clear_messages(fields, message):
    assert message in _message({"RWY": _ils(**fields)})


@pytest.mark.parametrize("category", ["I", "II", "III", 2, "cat iii", "2"])
def test_category_spellings(category):
    section = NavaidsSection.model_validate({"R": _ils(errors={"category": category})})
    assert section["R"].errors.category in ("I", "II", "III")


@pytest.mark.parametrize(
    "definitions, message",
    [
        ({"X": {"type": "tacan"}}, "navaid X: unknown type 'tacan' (allowed: ils, vor, dme,"),
        ({"X": {"course_deg": 3.0}}, "a navaid needs `type: ils`"),
        ({"X": 3}, "a navaid needs `type: ils`"),
        ({"a/b": _ils()}, "use letters, digits"),
        ({"D": {"type": "dme"}}, "give exactly one of position, colocated_with"),
        ({"D": {"type": "dme", "colocated_with": "Q"}}, "colocated_with 'Q' is not a navaid"),
        (
            {"D": {"type": "dme", "position": {"at": [0.0, 0.0]}},
             "E": {"type": "dme", "colocated_with": "D"}},
            "must name an ILS, VOR or VOR/DME",
        ),
        ({"V": {"type": "vor", "position": {"at": [0.0, 0.0]}}}, "course_deg"),
        (
            {"V": {"type": "vor", "position": {"at": [0.0, 0.0], "right": 3.0}, "course_deg": 0.0}},
            "`right` goes with ahead",
        ),
        (
            {"V": {"type": "vor", "position": {"ahead": -1.0}, "course_deg": 0.0}},
            "greater than or equal to 0",
        ),
        ([1, 2], "navaids must be a mapping"),
    ],
)  # fmt: skip
def test_bad_section_definitions_give_clear_messages(definitions, message):
    assert message in _message(definitions)


def test_error_locations_leave_out_the_type_tags(tmp_path):
    """In a scenario file, a problem names navaids.<aid>.<field> and its line."""
    from pydantic import BaseModel

    from fdc_cli.formats.documents import problems_from_pydantic, read_document

    class Scenario(BaseModel):
        navaids: NavaidsSection

    path = tmp_path / "s.yaml"
    path.write_text(
        "navaids:\n  RWY27:\n    type: ils\n    threshold: {ahead: 5000}\n"
        "    runway_heading_deg: 270\n    glide_path_deg: '3'\n"
    )
    document = read_document(path)
    with pytest.raises(ValidationError) as info:
        Scenario.model_validate(document.data)
    (problem,) = problems_from_pydantic(document, info.value)
    assert problem.field == "navaids.RWY27.glide_path_deg" and problem.line == 6


def test_json_schema_of_the_section():
    schema = NavaidsSection.model_json_schema()
    assert "ILSDefinition" in schema["$defs"] and "VORDMEDefinition" in schema["$defs"]
    ils_props = schema["$defs"]["ILSDefinition"]["properties"]
    assert all("description" in p for p in ils_props.values())
