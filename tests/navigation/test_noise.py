"""ILS, VOR and DME noise: variance, seeding, reproducibility, the kernel lookup (05 §5.3)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fdc_cli.navigation import noise_sequences
from fdc_cli.navigation.noise import (
    NASA_GS,
    NASA_LOC,
    NoiseTable,
    agard_filter,
    discretise,
    noise_at,
    noise_sequence,
    stream_seed,
)

from .conftest import encode


@pytest.mark.parametrize("L", [130.0, 85.0])  # localizer, glideslope
def test_agard_standard_deviation_is_sigma_within_3_percent(L):
    f = agard_filter(15.0, L, 40.0)
    assert f.variance() == pytest.approx(15.0**2)
    dt = 0.05
    for seed in (1, 2, 3):
        y = noise_sequence(f, dt, 1_000_000, stream_seed(seed, "RWY", 0))  # 50 000 s
        assert np.std(y) == pytest.approx(15.0, rel=0.03)
        assert abs(np.mean(y)) < 1.0


def test_agard_standard_deviation_does_not_depend_on_the_sample_time():
    f = agard_filter(15.0, 85.0, 40.0)
    for dt in (0.002, 0.01, 0.1):
        P = discretise(f, dt)[3]
        C = discretise(f, dt)[2]
        assert math.sqrt(C @ P @ C) == pytest.approx(15.0, rel=1e-3)
    y = noise_sequence(f, 0.2, 300_000, stream_seed(5, "RWY", 1))
    assert np.std(y) == pytest.approx(15.0, rel=0.03)


def test_agard_correlation_time_is_L_over_V():
    f = agard_filter(15.0, 130.0, 40.0)  # τ = 3.25 s
    dt = 0.05
    y = noise_sequence(f, dt, 1_000_000, stream_seed(7, "RWY", 0))
    lag = round(3.25 / dt)
    r = np.mean(y[:-lag] * y[lag:]) / np.var(y)
    assert r == pytest.approx(math.exp(-1.0), abs=0.03)


@pytest.mark.parametrize("f", [NASA_GS, NASA_LOC], ids=["gs", "loc"])
def test_nasa_models_have_their_analytic_variance(f):
    y = noise_sequence(f, 0.01, 2_000_000, stream_seed(11, "RWY", 0))
    assert np.var(y) == pytest.approx(f.variance(), rel=0.06)
    if f is NASA_GS:
        assert f.variance() == pytest.approx(3.9875**2 / 0.5)


def test_seeded_reproducible_independent_streams():
    section = {
        "A": {
            "type": "ils", "threshold": {"at": [0.0, 0.0]}, "runway_heading_deg": 0.0,
            "noise": {"localizer": "agard", "glideslope": "agard"},
        },
        "V": {
            "type": "vordme", "position": {"at": [0.0, 0.0]}, "course_deg": 0.0,
            "noise": {"sigma_deg": 1.0}, "dme_noise": {"sigma_m": 30.0},
        },
    }  # fmt: skip
    e = encode(section)
    assert len(e.channels) == 4
    t1 = noise_sequences(e, 42, 200.0, 0.01)
    t2 = noise_sequences(e, 42, 200.0, 0.01)
    np.testing.assert_array_equal(t1.values, t2.values)
    t3 = noise_sequences(e, 43, 200.0, 0.01)
    assert not np.allclose(t1.values, t3.values)
    # independent components: weakly correlated over a long run
    long = noise_sequences(e, 1, 20_000.0, 0.05)
    c = np.corrcoef(long.values[:, : long.count.min()])
    assert np.abs(c[np.triu_indices(4, 1)]).max() < 0.1
    # a longer run starts with the same noise; other aids do not change an aid's noise
    longer = noise_sequences(e, 42, 400.0, 0.01)
    np.testing.assert_array_equal(longer.values[:, : t1.count[0]], t1.values)
    alone = noise_sequences(encode({"V": section["V"]}), 42, 200.0, 0.01)
    np.testing.assert_array_equal(alone.values, t1.values[2:])


def test_per_aid_sample_time():
    e = encode(
        {
            "V": {
                "type": "vor", "position": {"at": [0.0, 0.0]}, "course_deg": 0.0,
                "noise": {"sigma_deg": 1.0, "sample_time": 0.1},
            }
        }
    )  # fmt: skip
    table = noise_sequences(e, 0, 10.0, 0.01)
    assert table.dt.tolist() == [0.1] and table.count.tolist() == [102]


def test_kernel_lookup_interpolates_and_holds():
    table = NoiseTable.stack([(np.array([0.0, 1.0, 3.0]), 0.5), (np.array([5.0]), 1.0)])
    assert noise_at(table.values, table.dt, table.count, 0, 0.25) == pytest.approx(0.5)
    assert noise_at(table.values, table.dt, table.count, 0, 0.75) == pytest.approx(2.0)
    assert noise_at(table.values, table.dt, table.count, 0, 9.0) == 3.0
    assert noise_at(table.values, table.dt, table.count, 0, -1.0) == 0.0
    assert noise_at(table.values, table.dt, table.count, 1, 0.3) == 5.0
    assert noise_at(table.values, table.dt, table.count, -1.0, 0.3) == 0.0
    assert table.at(0, [0.5, 1.0]).tolist() == [1.0, 3.0]
