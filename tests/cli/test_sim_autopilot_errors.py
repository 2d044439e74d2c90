"""`fdc sim` rejects bad autopilot definitions with exit status 2, naming file and field."""

from __future__ import annotations

import pytest

BASE = """\
initial:
  trim: {speed: 45, altitude: 600}
time: {duration: 1, step: 0.01}
"""
ILS = """\
navaids:
  RWY:
    type: ils
    threshold: {ahead: 5000}
"""


@pytest.mark.parametrize(
    ("section", "field", "message"),
    [
        ("autopilot:\n  modes: [ALH, XYZ]\n", "autopilot: modes", "unknown mode(s) 'XYZ'"),
        ("autopilot:\n  modes: [ALH, NAV]\n", "autopilot", "mode NAV needs a VOR"),
        ("autopilot:\n  modes: [GS]\n", "autopilot", "mode GS needs an ILS"),
        (ILS + "autopilot:\n  modes: [ALH, LOC]\n  events:\n    - {at: 5, engage: [FLY]}\n",
         "autopilot.events[0]", "unknown mode(s) 'FLY'"),
        ("autopilot:\n  modes: [PAH]\n  references: {pitch_deg: {steps: [{size: 25}]}}\n",
         "autopilot.references", "pitch_deg changes reach 0..25 deg"),
        ("autopilot:\n  modes: [ALS]\n  references: {climb_rate: {value: 12}}\n",
         "autopilot.references", "climb_rate reaches 12 m/s"),
        ("autopilot:\n  modes: [PAH, RAH]\n  references: {roll_deg: {value: 40}}\n",
         "autopilot.references", "roll_deg reaches 40 deg"),
    ],
)  # fmt: skip
def test_bad_autopilot_definition_exits_2_naming_file_and_field(
    fdc, tmp_path, section, field, message
):
    path = tmp_path / "bad-autopilot.yaml"
    path.write_text(BASE + section)
    result = fdc("sim", path, "-o", tmp_path / "r.h5")
    assert result.code == 2, (result.out, result.err)
    assert str(path) in result.err
    assert field in result.err
    assert message in result.err
    assert not (tmp_path / "r.h5").exists()
