"""navigation_signals on recorded states: equal to the kernels and wrappers, noise, ensembles."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fdc_cli.navigation import (
    N_OUT,
    all_navaid_signals,
    descriptions,
    dme,
    ils,
    navigation_signals,
    noise_sequences,
    signal_info,
    units,
    vor,
)
from fdc_cli.navigation.layout import DME_NOISE, ILS_NOISE_GS, ILS_NOISE_LOC, VOR_NOISE

from .conftest import encode

SECTION = {
    "RWY": {
        "type": "ils", "threshold": {"ahead": 6000.0}, "runway_heading_deg": 90.0,
        "errors": {"category": "I"}, "noise": {"localizer": "agard", "glideslope": "nasa"},
    },
    "VD": {
        "type": "vordme", "position": {"ahead": 3000.0}, "course_deg": 90.0, "mode": "course",
        "noise": {"sigma_deg": 0.5, "time_constant": 2.0}, "dme_noise": {"sigma_m": 20.0},
    },
    "D": {"type": "dme", "colocated_with": "RWY"},
}  # fmt: skip


def track(n=201, members=None):
    """A straight descent eastwards from (0, 0, 300 m) over 100 s."""
    t = np.linspace(0.0, 100.0, n)
    X = np.zeros((n, 12))
    X[:, 0] = 45.0
    X[:, 6] = math.radians(90.0) + 0.01 * np.sin(t)
    X[:, 10] = 45.0 * t
    X[:, 9] = 20.0 * np.sin(0.05 * t)
    X[:, 11] = 300.0 - 2.3 * t
    if members:
        X = np.stack([X + np.r_[np.zeros(9), 10.0 * m, 0.0, 0.0] for m in range(members)])
    return t, X


def x0_of(X):
    return X[0] if X.ndim == 2 else X[0, 0]


def test_signals_equal_the_wrappers_with_the_noise_of_the_table():
    t, X = track()
    e = encode(SECTION, x0_of(X))
    nav = navigation_signals(e, t, X, seed=5, sample_time=0.01)
    table = noise_sequences(e, 5, t[-1], 0.01)
    xe, ye, H, psi = X[:, 9], X[:, 10], X[:, 11], X[:, 6]
    r = e.row("RWY")
    n_loc, n_gs = table.at(int(r[ILS_NOISE_LOC]), t), table.at(int(r[ILS_NOISE_GS]), t)
    assert np.std(n_loc) > 1.0 and np.std(n_gs) > 1.0
    expected = ils(xe, ye, H, r, n_loc, n_gs)
    for name, values in expected.items():
        np.testing.assert_allclose(nav["RWY"][name], values, rtol=1e-12, atol=1e-12, err_msg=name)
    v = e.row("VD")
    expected = vor(xe, ye, H, psi, v, table.at(int(v[VOR_NOISE]), t))
    expected |= dme(xe, ye, H, v, table.at(int(v[DME_NOISE]), t))
    assert set(nav["VD"]) == set(expected)
    for name, values in expected.items():
        np.testing.assert_allclose(nav["VD"][name], values, rtol=1e-12, atol=1e-12, err_msg=name)
    expected = dme(xe, ye, H, e.row("D"))
    for name, values in expected.items():
        np.testing.assert_array_equal(nav["D"][name], values)
    assert nav["RWY"]["loc_flag"].dtype == bool


def test_loop_kernel_fills_one_row_per_aid():
    t, X = track(11)
    e = encode(SECTION, X[0])
    table = noise_sequences(e, 9, t[-1], 0.01)
    nav = navigation_signals(e, t, X, seed=9, sample_time=0.01)
    out = np.zeros((len(e), N_OUT))
    all_navaid_signals(t[4], X[4], e.params, table.values, table.dt, table.count, out)
    info = signal_info(e)
    for a, name in enumerate(e.names):
        for k, sig in enumerate(info[name]):
            assert out[a, k] == pytest.approx(float(nav[name][sig.name][4]), abs=1e-12)


def test_same_seed_same_signals_and_no_noise_without_models():
    t, X = track()
    e = encode(SECTION, X[0])
    a = navigation_signals(e, t, X, seed=1)
    b = navigation_signals(e, t, X, seed=1)
    c = navigation_signals(e, t, X, seed=2)
    np.testing.assert_array_equal(a["RWY"]["i_loc"], b["RWY"]["i_loc"])
    assert not np.allclose(a["RWY"]["i_loc"], c["RWY"]["i_loc"])
    quiet = encode({"RWY": {k: v for k, v in SECTION["RWY"].items() if k != "noise"}}, X[0])
    q1 = navigation_signals(quiet, t, X, seed=1)
    q2 = navigation_signals(quiet, t, X, seed=2)
    np.testing.assert_array_equal(q1["RWY"]["i_loc"], q2["RWY"]["i_loc"])


def test_ensembles_member_first():
    t, X = track(51, members=3)
    encodings = [encode(SECTION, X[m, 0]) for m in range(3)]
    nav = navigation_signals(encodings, t, X, seed=[11, 12, 13])
    assert nav["RWY"]["i_loc"].shape == (3, 51) and nav["VD"]["to_flag"].shape == (3, 51)
    one = navigation_signals(encodings[1], t, X[1], seed=12)
    for name, values in one["RWY"].items():
        np.testing.assert_array_equal(nav["RWY"][name][1], values)
    # one encoding and one seed for all members: split like the engine's member seeds
    shared = navigation_signals(encodings[0], t, X, seed=4)
    assert not np.allclose(shared["RWY"]["i_loc"][0], shared["RWY"]["i_loc"][1])
    with pytest.raises(ValueError, match="seeds for 3 members"):
        navigation_signals(encodings, t, X, seed=[1, 2])
    with pytest.raises(ValueError, match="shape"):
        navigation_signals(encodings[0], t, X[0, :10], seed=1)


def test_units_and_descriptions():
    e = encode(SECTION)
    u, d = units(e), descriptions(e)
    assert u["RWY"]["i_loc"] == "uA" and u["RWY"]["Gamma_loc"] == "rad"
    assert u["VD"]["QDR"] == "rad" and u["VD"]["dme_nm"] == "NM" and u["D"]["dme"] == "m"
    assert u["RWY"]["loc_flag"] == "1"
    assert all(text for aid in d.values() for text in aid.values())
    assert [s.name for s in signal_info(e)["D"]] == [
        "dme",
        "dme_nm",
        "dme_ground",
        "dme_range_flag",
    ]
