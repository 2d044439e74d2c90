"""The `autopilot:` scenario section: validation messages (spec 07 §7.7)."""

from __future__ import annotations

import numpy as np
import pytest
from pydantic import ValidationError

from fdc_cli.autopilot import AutopilotSection, check_navaids, encode_autopilot

NAV = {"RWY": "ils", "SPY": "vordme"}


def _error(data, context=None) -> str:
    with pytest.raises(ValidationError) as info:
        AutopilotSection.model_validate(data, context=context)
    return str(info.value)


def test_a_full_section_validates_and_encodes():
    s = AutopilotSection.model_validate(
        {
            "modes": ["ALH", "LOC"],
            "references": {
                "altitude": {"value": 700.0},
                "heading_deg": {"steps": [{"size": 20.0}]},
            },
            "events": [
                {"when": {"captured": "LOC"}, "engage": ["GS"]},
                {"when": {"signal": "H", "below": 300.0}, "engage": ["GA"]},
                {"at": 100.0, "disengage": ["asymmetric"]},
            ],
            "sensors": {"delays": True, "altitude": "averaged"},
            "fcc": {"type": "discrete", "sample_rate": 50.0},
            "actuators": 35,
        },
        context={"navaids": NAV},
    )
    assert check_navaids(s, NAV) == {"ils": "RWY"}
    x0 = np.array([45.0, 0.126, 0, 0, 0, 0, 0, 0.126, 0, 0, 0, 609.6])
    enc = encode_autopilot(AutopilotSection(modes=["PAH"]), x0, np.zeros(6))
    assert enc.actuator_set == 45 and enc.n_states == 23
    assert "ddeltae_ap" in enc.signal_names and len(enc.signal_units) == len(enc.signal_names)


def test_unknown_mode():
    assert "unknown mode(s) 'AUTOLAND'" in _error({"modes": ["PAH", "AUTOLAND"]})
    assert "at most one symmetric" in _error({"modes": ["PAH", "ALH"]})


def test_nav_without_a_vor_and_gs_without_an_ils():
    msg = _error({"modes": ["NAV"]}, {"navaids": {"RWY": "ils"}})
    assert "mode NAV needs a VOR" in msg
    msg = _error({"events": [{"at": 5.0, "engage": ["GS"]}]}, {"navaids": {"SPY": "vor"}})
    assert "mode GS needs an ILS" in msg
    with pytest.raises(ValueError, match="mode LOC needs an ILS"):
        encode_autopilot({"modes": ["LOC"]}, np.r_[45.0, np.zeros(11)], np.zeros(6))


def test_references_out_of_range():
    assert "pitch attitude hold limits" in _error(
        {"references": {"pitch_deg": {"steps": [{"size": 25.0}]}}}
    )
    assert "roll attitude hold limits" in _error(
        {"references": {"roll_deg": {"steps": [{"size": 45.0}]}}}
    )
    assert "climb_rate reaches 12" in _error({"references": {"climb_rate": {"value": 12.0}}})
    assert "altitude reaches" in _error({"references": {"altitude": {"value": 20000.0}}})


def test_bad_events_and_fields():
    assert "exactly one of `at`" in _error({"events": [{"engage": ["PAH"]}]})
    assert "unknown signal 'Hbaro'" in _error(
        {"events": [{"when": {"signal": "Hbaro", "below": 1.0}, "engage": ["PAH"]}]}
    )
    assert "Extra inputs are not permitted" in _error({"mode": ["PAH"]})
    assert "Input should be" in _error({"actuators": 40})
    msg = _error(
        {"events": [{"when": {"signal": "ILS9.Hf", "below": 60.0}, "engage": ["GA"]}]},
        {"navaids": NAV},
    )
    assert "no navaid named 'ILS9'" in msg
