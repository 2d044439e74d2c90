"""Input tables read at the edge: CSV files of table pieces, with file and line in messages."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fdc_cli.errors import InputFileError
from fdc_cli.formats.input_tables import read_input_tables, read_table_csv
from fdc_cli.simulation.pilot_inputs import InputsSection, encode_inputs, evaluate_inputs

DEG = math.pi / 180


def section(**channels) -> InputsSection:
    return InputsSection.model_validate(channels)


def test_csv_table_with_header_relative_to_base_dir(tmp_path):
    (tmp_path / "tables").mkdir()
    (tmp_path / "tables" / "de.csv").write_text("# elevator\ntime,value\n0,0\n1, 2\n\n3,2\n")
    inputs = section(deltae=[{"type": "table", "file": "tables/de.csv", "file_value_deg": True}])
    tables = read_input_tables(inputs, tmp_path)
    assert list(tables) == ["tables/de.csv"]
    times, values = read_table_csv(tmp_path / "tables" / "de.csv")
    np.testing.assert_allclose(times, [0, 1, 3])
    np.testing.assert_allclose(values, [0, 2, 2])
    np.testing.assert_array_equal(tables["tables/de.csv"][0], times)
    e = encode_inputs(inputs, tables)
    np.testing.assert_allclose(
        evaluate_inputs(e, [0.5, 2.0, 5.0])[:, 0], [DEG, 2 * DEG, 2 * DEG], rtol=1e-15
    )


def test_absolute_path_and_a_file_named_twice_is_read_once(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("0,1\n2,3\n")
    inputs = section(
        deltae=[{"type": "table", "file": str(path)}], pz=[{"type": "table", "file": str(path)}]
    )
    tables = read_input_tables(inputs, tmp_path / "elsewhere")
    assert list(tables) == [str(path)]
    assert read_input_tables(section(), tmp_path) == {}


def test_csv_table_missing_file_is_named(tmp_path):
    inputs = section(
        pz=[{"type": "table", "file": "nope.csv"}], n=[{"type": "table", "file": "gone.csv"}]
    )
    with pytest.raises(InputFileError) as info:
        read_input_tables(inputs, tmp_path, source="scenario.yaml")
    first, second = info.value.problems  # every missing file, in channel order
    assert first.file == "scenario.yaml" and second.file == "scenario.yaml"
    assert (first.field, second.field) == ("inputs.n[0].file", "inputs.pz[0].file")
    assert str(tmp_path / "gone.csv") in first.message
    assert str(tmp_path / "nope.csv") in second.message


@pytest.mark.parametrize(
    "text, line, message",
    [
        ("time,value\n0,1\n1,2\n1,3\n", 4, "strictly increasing"),
        ("0,1\n1,2,3\n", 2, "expected 2 columns"),
        ("0,1\n1,abc\n", 2, "not a number"),
        ("0,1\n1,inf\n", 2, "finite"),
        ("time,value\n", None, "no data rows"),
    ],
)
def test_csv_table_problems_name_file_and_line(tmp_path, text, line, message):
    path = tmp_path / "t.csv"
    path.write_text(text)
    with pytest.raises(InputFileError) as info:
        read_input_tables(section(deltae=[{"type": "table", "file": "t.csv"}]), tmp_path)
    [problem] = info.value.problems
    assert problem.file == str(path)
    assert problem.line == line
    assert message in problem.message
    assert str(problem).startswith(f"{path}:{line}:" if line else f"{path}:")


def test_unreadable_file_is_a_problem_not_a_traceback(tmp_path):
    path = tmp_path / "t.csv"
    path.write_bytes(b"\xff\xfe0,1\n")
    with pytest.raises(InputFileError, match="cannot be read"):
        read_table_csv(path)
