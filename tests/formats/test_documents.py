"""Reading YAML and TOML within limits: alias bombs, recursion, depth, odd keys and values
(issue 16, items 1 and 11). The hand cases are the fuzz corpus's (tests/fuzz/corpus)."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from fdc_cli.errors import InputFileError
from fdc_cli.formats.documents import MAX_DEPTH, parse_yaml_text, read_document

CORPUS = Path(__file__).resolve().parents[1] / "fuzz" / "corpus"


def problems_of(path: Path) -> list:
    with pytest.raises(InputFileError) as info:
        read_document(path)
    return info.value.problems


def alias_bomb(levels: int) -> str:
    text = "b0: &b0 [x, x, x, x, x, x, x, x, x]\n"
    for k in range(1, levels):
        text += f"b{k}: &b{k} [" + ", ".join([f"*b{k - 1}"] * 9) + "]\n"
    return text


def test_an_alias_bomb_is_refused_quickly_with_one_message(tmp_path):
    path = tmp_path / "bomb.yaml"
    path.write_text(alias_bomb(9))  # 9**9 = 387 million nodes when expanded
    assert len(path.read_bytes()) < 600
    started = time.perf_counter()
    (problem,) = problems_of(path)
    assert time.perf_counter() - started < 5.0
    assert problem.file == str(path) and "alias" in problem.message
    assert "100000 nodes" in problem.message


def test_aliases_of_ordinary_size_are_followed(tmp_path):
    path = tmp_path / "ok.yaml"
    path.write_text("base: &b {speed: 45, altitude: 600}\nfirst: *b\nsecond: *b\n")
    data = read_document(path).data
    assert data["first"] == data["second"] == {"speed": 45, "altitude": 600}


@pytest.mark.parametrize(
    ("name", "line", "field", "words"),
    [
        ("scenario-alias-bomb.yaml", None, "", "alias bomb"),
        ("scenario-recursive-alias.yaml", 3, "", "recursive"),
        ("scenario-deep-nesting.yaml", None, "", f"more than {MAX_DEPTH} levels"),
        ("scenario-complex-key.yaml", 3, "", "a key must be a plain name"),
        ("scenario-bad-date.yaml", 3, "description", "'2010-13-45' (month must be in 1..12)"),
    ],
)
def test_the_hand_cases_are_problems_not_tracebacks(name, line, field, words):
    (problem,) = problems_of(CORPUS / name)
    assert words in problem.message
    assert problem.field == field
    if line is not None:
        assert problem.line == line


def test_nesting_up_to_the_limit_is_read_and_deeper_is_refused(tmp_path):
    ok, deep = tmp_path / "ok.yaml", tmp_path / "deep.yaml"
    ok.write_text("a: " + "[" * (MAX_DEPTH - 2) + "]" * (MAX_DEPTH - 2) + "\n")
    deep.write_text("a: " + "[" * (MAX_DEPTH + 1) + "]" * (MAX_DEPTH + 1) + "\n")
    assert isinstance(read_document(ok).data["a"], list)
    (problem,) = problems_of(deep)
    assert "levels deep" in problem.message


@pytest.mark.parametrize("depth", [MAX_DEPTH + 5, 5000])
def test_deep_toml_is_refused(tmp_path, depth):
    path = tmp_path / "deep.toml"
    path.write_text("a = " + "[" * depth + "]" * depth + "\n")
    (problem,) = problems_of(path)
    assert "invalid TOML" in problem.message and "levels deep" in problem.message


def test_text_values_are_read_with_the_same_limits():
    assert parse_yaml_text("a: [1, 2]") == {"a": [1, 2]}
    with pytest.raises(InputFileError, match="recursive"):
        parse_yaml_text("&a [*a]", "--set value")


@pytest.mark.parametrize(
    "reader",
    ["scenario", "aircraft", "campaign", "trim"],
)
def test_every_reader_refuses_an_alias_bomb(tmp_path, reader):
    from fdc_cli.batch.campaign import read_campaign
    from fdc_cli.formats.aircraft_file import read_aircraft_file
    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.formats.trim_file import read_trim

    read = {"scenario": read_scenario, "aircraft": read_aircraft_file,
            "campaign": read_campaign, "trim": read_trim}[reader]  # fmt: skip
    path = tmp_path / f"{reader}.yaml"
    path.write_text(alias_bomb(9))
    started = time.perf_counter()
    with pytest.raises(InputFileError, match="alias bomb"):
        read(path)
    assert time.perf_counter() - started < 5.0


def test_a_deeply_nested_json_trim_file_is_refused(tmp_path):
    from fdc_cli.formats.trim_file import read_trim

    path = tmp_path / "trim.json"
    path.write_text('{"state": ' + "[" * 100_000 + "]" * 100_000 + "}")
    with pytest.raises(InputFileError, match="nested too deeply"):
        read_trim(path)


@pytest.mark.parametrize("name", ["folder.yaml", "big.yaml"])
def test_folders_and_huge_files_are_refused_unread(tmp_path, monkeypatch, name):
    from fdc_cli.formats import documents

    path = tmp_path / name
    if name == "folder.yaml":
        path.mkdir()
        words = "not a regular file"
    else:
        monkeypatch.setattr(documents, "MAX_BYTES", 1000)
        path.write_text("a: 1\n" * 300)
        words = "larger than"
    (problem,) = problems_of(path)
    assert words in problem.message
