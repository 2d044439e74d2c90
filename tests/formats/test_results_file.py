"""Results files that grow as the run goes: chunk by chunk, they read as a file written at
once; an interrupted run's file ends at its last sample; a run that fails leaves nothing."""

from __future__ import annotations

import itertools

import h5py
import numpy as np
import pytest

from fdc_cli.formats import results_file
from fdc_cli.formats.hdf5_results import read_results, write_results
from fdc_cli.formats.results_file import ResultsFile
from fdc_cli.model.signals import Signal
from fdc_cli.simulation.recording import RecordLayout
from fdc_cli.simulation.results import Results

from .test_hdf5_results import make_results


def _streamed_groups(results: Results) -> list[str]:
    return [g for g in results.groups if not g.startswith("navigation")]


def _layout(results: Results) -> RecordLayout:
    """The columns a run would stream: every group but navigation (added after the run)."""
    columns = tuple(
        (g, Signal(n, results.units[g][n], results.descriptions[g][n]))
        for g in _streamed_groups(results)
        for n in results.groups[g]
    )
    return RecordLayout(columns, results.members, len(results.time))


def _records(results: Results, start: int, stop: int) -> np.ndarray:
    """(N, stop - start, columns) of the streamed signals, as the integration holds them."""
    values = [
        np.atleast_2d(results.groups[g][n])[:, start:stop]
        for g in _streamed_groups(results)
        for n in results.groups[g]
    ]
    return np.stack(values, axis=-1)


def _first(results: Results, n: int) -> Results:
    """The results of the first n samples (an interrupted run)."""
    groups = {g: {k: v[..., :n] for k, v in s.items()} for g, s in results.groups.items()}
    return Results(results.time[:n], groups, results.members, results.units,
                   results.descriptions, results.trim, results.metadata)  # fmt: skip


def _grow(path, results: Results, splits: list[int], finished: Results | None = None):
    with ResultsFile(path) as sink:
        sink.begin(_layout(results))
        for start, stop in itertools.pairwise(splits):
            sink.append(results.time[start:stop], _records(results, start, stop))
        sink.finish(finished or results)


def _objects(path) -> dict[str, dict]:
    """Every object of a file with its attributes (dimension references left out) and, for
    datasets, its values."""
    found = {}
    with h5py.File(path) as f:
        found["/"] = dict(f.attrs)

        def visit(name, item):
            references = ("DIMENSION_LIST", "REFERENCE_LIST")
            attrs = {k: v for k, v in item.attrs.items() if k not in references}
            if isinstance(item, h5py.Dataset):
                attrs["values"] = item[()]
                attrs["scales"] = [[s.name for s in d.values()] for d in item.dims]
            found[name] = attrs

        f.visititems(visit)
    return found


@pytest.mark.parametrize("members", [None, 3])
@pytest.mark.parametrize("on_disk", [False, True])
def test_a_file_grown_chunk_by_chunk_reads_as_one_written_at_once(
    tmp_path, monkeypatch, members, on_disk
):
    if on_disk:  # larger files are built in a temporary file beside the target
        monkeypatch.setattr(results_file, "IN_MEMORY_LIMIT", -1)
    results = make_results(members)
    write_results(results, tmp_path / "once.h5")
    _grow(tmp_path / "grown.h5", results, [0, 1, 20, 51])
    once, grown = _objects(tmp_path / "once.h5"), _objects(tmp_path / "grown.h5")
    assert list(grown) == list(once)  # the same objects in the same order
    for name, attrs in once.items():
        assert list(grown[name]) == list(attrs), name
        for key, value in attrs.items():
            np.testing.assert_array_equal(grown[name][key], value, err_msg=f"{name} {key}")
    back = read_results(tmp_path / "grown.h5")
    np.testing.assert_array_equal(back["states/V"], results["states/V"])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["grown.h5", "once.h5"]


def test_an_interrupted_file_ends_at_its_last_computed_sample(tmp_path):
    results = make_results(3)
    partial = _first(results, 20)
    _grow(tmp_path / "partial.h5", results, [0, 12, 20], finished=partial)
    with h5py.File(tmp_path / "partial.h5") as f:
        assert f["time"].shape == (20,) and f["states/time"][-1] == results.time[19]
        assert f["states/V"].shape == (3, 20) and f["states/V"].maxshape == (3, None)
        assert f["states/V"].chunks is not None
    back = read_results(tmp_path / "partial.h5")
    np.testing.assert_array_equal(back["states/V"], results["states/V"][:, :20])
    assert np.isfinite(back["states/V"]).all()


def test_samples_written_after_the_last_chunk_are_added_at_the_end(tmp_path):
    """Samples computed after the last hand-over (an interrupt between a chunk and its
    write) reach the file with the results."""
    results = make_results(None)
    _grow(tmp_path / "r.h5", results, [0, 10])
    np.testing.assert_array_equal(read_results(tmp_path / "r.h5")["q"], results["q"])


def test_a_run_that_ends_otherwise_leaves_no_file(tmp_path, monkeypatch):
    monkeypatch.setattr(results_file, "IN_MEMORY_LIMIT", -1)
    results = make_results(None)
    with pytest.raises(RuntimeError), ResultsFile(tmp_path / "r.h5") as sink:
        sink.begin(_layout(results))
        sink.append(results.time[:5], _records(results, 0, 5))
        assert [p.name[:6] for p in tmp_path.iterdir()] == [".r.h5."]  # growing
        assert not (tmp_path / "r.h5").exists()
        raise RuntimeError("the run failed")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("compression", ["gzip", "lzf"])
def test_compressed_files_hold_the_same_values_in_less_space(tmp_path, compression):
    t = np.arange(20001) * 0.01
    smooth = {f"s{k}": np.sin(0.1 * (k + 1) * t) + 45.0 for k in range(4)}
    results = Results(t, {"states": smooth}, None)
    write_results(results, tmp_path / "plain.h5")
    write_results(results, tmp_path / "packed.h5", compression=compression)
    back = read_results(tmp_path / "packed.h5")
    for name, values in smooth.items():
        np.testing.assert_array_equal(back[name], values)
    assert (tmp_path / "packed.h5").stat().st_size < 0.9 * (tmp_path / "plain.h5").stat().st_size
