"""Navigation signals recorded in a simulation equal the library on the recorded positions."""

import numpy as np

from fdc_cli.formats.scenario_file import read_scenario
from fdc_cli.navigation.ils import ils
from fdc_cli.navigation.signals import encode_navaids
from fdc_cli.simulation.engine import simulate

from ..conftest import ROOT


def test_recorded_ils_signals_match_the_library():
    loaded = read_scenario(ROOT / "scenarios" / "ils-straight-in.yaml", ["time.duration=30"])
    r = simulate(loaded.scenario, loaded.resources)
    assert "navigation/RWY27" in r.groups and "navigation/RWY27-DME" in r.groups
    x0 = np.array(
        [
            r[name][0]
            for name in (
                "V",
                "alpha",
                "beta",
                "p",
                "q",
                "r",
                "psi",
                "theta",
                "phi",
                "xe",
                "ye",
                "H",
            )
        ]
    )
    encoded = encode_navaids(loaded.scenario.navaids, x0)
    prm = encoded.params[encoded.names.index("RWY27")]
    expected = ils(r["xe"], r["ye"], r["H"], prm)  # an ideal ILS: no noise, no errors
    for name in ("i_loc", "i_gs", "ddm_loc", "eps_gs"):
        np.testing.assert_allclose(
            r[f"navigation/RWY27/{name}"], expected[name], rtol=1e-12, atol=1e-12, err_msg=name
        )
    # on the centreline and the glide path, open loop: the deviations stay small
    assert np.max(np.abs(r["navigation/RWY27/i_loc"])) < 15.0
    assert np.max(np.abs(r["navigation/RWY27/i_gs"])) < 30.0
    assert r.units_of("navigation/RWY27/i_loc") == "uA"
