"""The trim file format: write, read back, FDC files, validation messages."""

from __future__ import annotations

import math

import pytest

from fdc_cli.analysis import TrimCondition, trim
from fdc_cli.errors import InputFileError
from fdc_cli.formats.trim_file import read_trim, write_trim

from .conftest import DATA


@pytest.mark.parametrize("suffix", [".yaml", ".toml", ".json"])
def test_write_read_round_trip(beaver, tmp_path, suffix):
    condition = TrimCondition(
        speed=40.0, altitude=500.0, turn_rate=math.radians(3.0), flaps=math.radians(10.0)
    )
    result = trim(beaver, condition)
    path = tmp_path / f"t{suffix}"
    write_trim(path, result, beaver)
    point = read_trim(path)
    assert point.x == pytest.approx(list(result.x), abs=0)
    assert point.u == pytest.approx(list(result.u), abs=0)
    assert point.aircraft_sha256 == beaver.file_sha256
    assert TrimCondition(**point.condition) == condition.resolved(beaver.nominal)
    if suffix == ".yaml":
        assert "turn_rate_deg_s: 3.0" in path.read_text()


@pytest.mark.parametrize("name", ["test.tri", "cr4520.tri", "test.lin"])
def test_reads_fdc_files(name):
    point = read_trim(DATA / name)
    assert len(point.x) == 12 and len(point.u) == 6
    assert point.x[0] > 30.0


def test_validation_messages(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("state: {V: 45}\ninputs: {deltae: 0.1}\ncondition: {spede: 45}\n")
    with pytest.raises(InputFileError) as info:
        read_trim(bad)
    text = "\n".join(info.value.messages())
    assert "state.alpha: required field is missing" in text
    assert "condition.spede: unknown field" in text
    assert "bad.yaml:1" in text


def test_unknown_suffix(tmp_path):
    with pytest.raises(InputFileError, match="unknown trim file type"):
        read_trim(tmp_path / "x.txt")
