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


def test_trim_files_name_the_aircraft_portably(beaver, tmp_path):
    import shutil

    from fdc_cli.formats.aircraft_file import BUNDLED_DIR, load_aircraft
    from fdc_cli.formats.trim_file import trim_aircraft

    result = trim(beaver, TrimCondition(speed=45.0, altitude=600.0))
    first, mine = tmp_path / "a", tmp_path / "a" / "aircraft"
    mine.mkdir(parents=True)
    shutil.copy(BUNDLED_DIR / "beaver.yaml", mine / "mine.yaml")
    write_trim(first / "bundled.yaml", result, beaver)
    own = load_aircraft(mine / "mine.yaml")
    write_trim(first / "own.yaml", result, own)
    text = (first / "bundled.yaml").read_text()
    assert "bundled: beaver" in text and str(BUNDLED_DIR) not in text
    assert "file: aircraft/mine.yaml" in (first / "own.yaml").read_text()
    moved = tmp_path / "elsewhere" / "b"
    moved.parent.mkdir()
    shutil.move(first, moved)  # the trim files and the aircraft folder beside them
    assert trim_aircraft(read_trim(moved / "bundled.yaml")) == "beaver"
    point = read_trim(moved / "own.yaml")
    assert load_aircraft(trim_aircraft(point)).file_sha256 == point.aircraft_sha256


def test_old_trim_files_with_absolute_paths_are_still_read(beaver, tmp_path):
    from fdc_cli.formats.trim_file import trim_aircraft

    result = trim(beaver, TrimCondition(speed=45.0, altitude=600.0))
    path = tmp_path / "t.yaml"
    write_trim(path, result, beaver)
    text = path.read_text()
    gone = "/old/checkout/fdc_cli/data/aircraft/beaver.yaml"
    old = tmp_path / "old.yaml"
    old.write_text(text.replace("bundled: beaver", f"file: {gone}"))
    assert trim_aircraft(read_trim(old)) == "beaver"  # by checksum
    old.write_text(text.replace("bundled: beaver", f"file: {gone}").replace(
        beaver.file_sha256, "f" * 64))  # fmt: skip
    assert trim_aircraft(read_trim(old)) == "beaver"  # by the bundled file name
    here = tmp_path / "here.yaml"
    here.write_text(text.replace("bundled: beaver", f"file: {beaver.file}"))
    assert trim_aircraft(read_trim(here)) == beaver.file  # an absolute path that exists
    old.write_text(text.replace("bundled: beaver", "file: /nowhere/x.yaml").replace(
        beaver.file_sha256, "f" * 64))  # fmt: skip
    with pytest.raises(InputFileError, match="aircraft file not found"):
        trim_aircraft(read_trim(old))
