"""Statistics against numpy; CSV and JSON export round trips."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fdc_cli.postprocessing import export
from fdc_cli.postprocessing.statistics import format_statistics, signal_statistics


def test_statistics_of_a_single_run_match_numpy(loaded):
    res = loaded["single"]
    rows = signal_statistics(res)
    assert [r.name for r in rows] == res.signal_names()
    by_name = {r.name: r for r in rows}
    for name in ("states/V", "states/alpha", "outputs/Cm", "inputs/deltae"):
        v, t, r = res[name], res.time, by_name[name]
        assert r.min == v.min() and r.max == v.max() and r.final == v[-1]
        assert r.mean == pytest.approx(v.mean(), rel=1e-14, abs=1e-300)
        assert r.t_min == t[np.argmin(v)] and r.t_max == t[np.argmax(v)]
        assert r.units == res.units_of(name)


def test_statistics_in_a_time_window(loaded):
    res = loaded["single"]
    (row,) = signal_statistics(res, ["V"], time_window=(1.0, 3.0))
    mask = (res.time >= 1.0) & (res.time <= 3.0)
    assert row.max == res["V"][mask].max() and row.final == res["V"][mask][-1]


def test_ensemble_statistics_per_member_and_across(loaded):
    ens = loaded["ensemble"]
    V = ens["V"]
    rows = signal_statistics(ens, ["V"], per_member=True)
    assert [r.member for r in rows] == list(range(ens.members))
    for r in rows:
        assert r.min == V[r.member].min() and r.final == V[r.member, -1]
    (across,) = signal_statistics(ens, ["V"])
    assert across.min == V.min() and across.max == V.max()
    assert across.mean == pytest.approx(V.mean(), rel=1e-14)
    assert across.final == pytest.approx(V[:, -1].mean(), rel=1e-14)
    assert across.final_std == pytest.approx(V[:, -1].std(), rel=1e-12)
    assert V[across.member_of_max].max() == V.max()


def test_stopped_members_ignore_nan(loaded):
    ens = loaded["ensemble_stopped"]
    H = ens["H"]
    assert np.isnan(H).any()
    rows = signal_statistics(ens, ["H"], per_member=True)
    for r in rows:
        finite = H[r.member][np.isfinite(H[r.member])]
        assert r.min == finite.min() and r.final == finite[-1]
    (across,) = signal_statistics(ens, ["H"])
    assert across.min == np.nanmin(H)
    json.dumps([r.to_dict() for r in rows], allow_nan=False)


def test_statistics_table(loaded):
    text = format_statistics(signal_statistics(loaded["single"], ["alpha"]), deg=True)
    assert "deg" in text and "states/alpha" in text


@pytest.mark.parametrize("kind", ["single", "ensemble", "ensemble_stopped"])
@pytest.mark.parametrize("units", ["row", "header"])
def test_csv_round_trip(loaded, kind, units):
    res = loaded[kind]
    table = export.read_csv(export.to_csv(res, units=units))
    np.testing.assert_array_equal(table.time, res.time)
    assert table.members == res.members
    for name in res.signal_names():
        np.testing.assert_array_equal(table.signals[name], res[name])
        assert table.units[name] == res.units_of(name)
    assert table.units["time"] == "s"


def test_csv_layout(loaded):
    text = export.to_csv(loaded["single"], ["V", "alpha"], time_window=(0, 0.25))
    lines = text.splitlines()
    assert lines[0] == "time,states/V,states/alpha"
    assert lines[1] == "s,m/s,rad"
    assert len(lines) == 2 + 3
    header = export.to_csv(loaded["single"], ["V"], units="header").splitlines()[0]
    assert header == "time [s],states/V [m/s]"
    ens = export.to_csv(loaded["ensemble"], ["V"]).splitlines()
    assert ens[0] == "member,time,states/V" and ens[2].startswith("0,0.0,")
    assert ens[-1].startswith(f"{loaded['ensemble'].members - 1},")


def test_json_export(loaded):
    res = loaded["ensemble_stopped"]
    data = json.loads(json.dumps(export.to_json_data(res, ["V", "H"]), allow_nan=False))
    assert data["format"] == "fdc-export/1" and data["members"] == res.members
    assert data["signals"]["states/H"]["units"] == "m"
    values = np.array(data["signals"]["states/H"]["values"], dtype=float)  # null -> nan
    np.testing.assert_array_equal(values, res["H"])
    assert data["metadata"]["seed"] == res.metadata["seed"]
