"""A sign error in any autopilot loop makes the closed loop unstable, and a test fails.

tests/autopilot/sign_error_probe.py linearises the linear Beaver with the autopilot kernels
(by central differences, interpreted so the gain schedule can be wrapped) with each loop's
gain as designed and with its sign flipped. The radio loops (GS, LOC, NAV) are covered by the
approach and VOR tests of tests/simulation/test_autopilot_approach.py, which require tracking
the beams within a few µA (and the radial within 0.3°); a reversed loop cannot track.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def probe() -> dict[str, list[float]]:
    result = subprocess.run(
        [sys.executable, "-m", "tests.autopilot.sign_error_probe"],
        env=dict(os.environ, FDC_DISABLE_JIT="1"),
        cwd=ROOT, capture_output=True, text=True, check=True,
    )  # fmt: skip
    return json.loads(result.stdout)


LOOPS = ["PAH pitch attitude", "PAH pitch damper", "ALH altitude", "ALS climb rate",
         "RAH roll attitude", "HH heading"]  # fmt: skip


@pytest.mark.parametrize("loop", LOOPS)
def test_a_sign_error_destabilises_the_loop(probe, loop):
    nominal, flipped = probe[loop]
    # as designed: no unstable mode (the largest real part is the neutral altitude or heading
    # integrator, within 3e-4 1/s); flipped: an unstable mode, observed 0.0077 1/s (pitch
    # damper, a slow divergence) to 1.35 1/s (pitch attitude)
    assert nominal < 1e-3, nominal
    assert flipped > 5e-3, flipped
