"""Navigation signals as block inputs: `<aid>.<signal>` on the controller's bus carries the
same values as the recorded navigation signals (computed after the run from the states,
with the same receiver noise), and the names are checked against the scenario's navaids."""

from __future__ import annotations

import numpy as np
import pytest

from fdc_cli import simulate
from fdc_cli.errors import InputFileError, UsageError

NAVAIDS = {
    "RWY27": {
        "type": "ils",
        "threshold": {"on_glide_path": True},
        "runway_heading_deg": 268,  # 2° off the track: the localizer deviation grows
        "elevation": 0,
        "glide_path_deg": -3,
        "noise": {"localizer": "agard", "glideslope": "agard"},
    },
    "DME27": {"type": "dme", "colocated_with": "RWY27", "ils_antenna": "glideslope"},
}


def _scenario(control: dict, **fields) -> dict:
    data = {
        "initial": {"trim": {"speed": 45, "altitude": 300, "heading_deg": 270, "gamma_deg": -3}},
        "time": {"duration": 20, "step": 0.01, "output_interval": 0.1},
        "navaids": NAVAIDS,
        "record": ["states", "control", "navigation"],
        "control": control,
    }
    data.update(fields)
    return data


READING = {
    "blocks": {
        "loc": {"type": "sum", "inputs": ["RWY27.i_loc"]},
        "height": {"type": "sum", "inputs": ["RWY27.Hf", "-RWY27.d_gs"]},
        "distance": {"type": "gain", "input": "DME27.dme", "gain": 1.0},
    }
}


@pytest.mark.parametrize("rate", [None, 20.0])
def test_blocks_read_the_navigation_signals_with_their_noise(rate):
    control = dict(READING, **({"sample_rate_hz": rate} if rate else {}))
    results = simulate(_scenario(control, seed=3))
    ils, dme = results.groups["navigation/RWY27"], results.groups["navigation/DME27"]
    blocks = results.groups["control"]
    assert np.ptp(ils["i_loc"]) > 5.0  # noisy, and drifting off the centreline
    # continuous: the same instant, the same noise sample; sampled at 20 Hz and held: the
    # recorded samples (10 Hz) fall on sample instants
    np.testing.assert_allclose(blocks["loc"], ils["i_loc"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(blocks["height"], ils["Hf"] - ils["d_gs"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(blocks["distance"], dme["dme"], rtol=0, atol=1e-6)
    assert results.units["control"]["loc"] == "uA"  # the units of what a sum adds
    assert results.units["control"]["height"] == "m"


def test_a_localizer_tracking_law_built_from_blocks_holds_the_centreline():
    """A lateral law on the localizer deviation angle Γ: bank demand from Γ and its rate (a
    PD law: y ≈ R Γ and ÿ ≈ g φ give ωn² = g kp / R; kp = 12, kd = 100 for R ≈ 4 km), an
    aileron loop on the bank error. Started 2° off the runway heading, the aircraft stays
    within 0.1° of the centreline; open loop the deviation grows past 0.5°."""
    control = {
        "blocks": {
            "track_error": {"type": "gain", "input": "RWY27.Gamma_loc", "gain": 1.0},
            "bank_demand": {
                "type": "pid",
                "input": "track_error",
                "kp": -12.0,
                "kd": -100.0,
                "derivative_filter_hz": 1.0,
                "output_limits_deg": [-20, 20],
            },
            "bank_error": {"type": "sum", "inputs": ["bank_demand", "-phi"]},
            "aileron": {
                "type": "pid",
                "input": "bank_error",
                "kp": -1.2,
                "ki": -0.1,
                "kd": -0.2,
                "derivative_filter_hz": 4.0,
                "output_limits_deg": [-15, 15],
            },
        },
        "outputs": {"deltaa": "aileron"},
        "actuators": {"deltaa": {"type": "first_order", "time_constant": 0.1}},
    }
    navaids = {"RWY27": {k: v for k, v in NAVAIDS["RWY27"].items() if k != "noise"}}
    closed = simulate(
        _scenario(
            control, navaids=navaids, time={"duration": 60, "step": 0.01, "output_interval": 0.1}
        )
    )
    opened = simulate(
        _scenario({}, navaids=navaids, time={"duration": 60, "step": 0.01, "output_interval": 0.1})
    )
    late = closed.time > 40
    deviation = closed.groups["navigation/RWY27"]["Gamma_loc"]
    assert np.max(np.abs(deviation[late])) < np.radians(0.1)
    assert abs(opened.groups["navigation/RWY27"]["Gamma_loc"][-1]) > np.radians(0.5)


@pytest.mark.parametrize(
    ("signal", "message"),
    [
        ("RWY28.i_loc", "no navaid named 'RWY28' (the scenario's navaids: RWY27, DME27)"),
        ("RWY27.i_locc", "RWY27.i_locc: unknown navigation signal 'i_locc' (did you mean 'i_loc'"),
        ("RWY27.dme_nm", "unknown ils signal 'RWY27.dme_nm'"),
        ("RWY27.nonsense", "RWY27.nonsense: unknown navigation signal 'nonsense'"),
    ],
)
def test_unknown_navigation_signals_are_named_with_the_field(tmp_path, signal, message):
    import yaml

    from fdc_cli.formats.scenario_file import read_scenario

    control = {"blocks": {"loc": {"type": "gain", "input": signal, "gain": 1.0}}}
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(_scenario(control), sort_keys=False))
    with pytest.raises((InputFileError, UsageError)) as error:
        read_scenario(path)
    text = str(error.value)
    assert "control.blocks.loc.input" in text and message in text
    assert f"{path}:" in text  # with the file (and line)
