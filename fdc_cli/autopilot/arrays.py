"""The autopilot's arrays as the compiled loop receives them: one named record per ensemble.

    arrays = stack_autopilots(encoded, navaids, noise_tables)
    # in the kernels, member i: arrays.prm[i], arrays.disc[i], arrays.nav_prm[i], ...

A named tuple, so that numba passes it to nopython kernels as one argument with attribute
access (no positional `arrays[k]`); the loop's `autopilot is None` test still compiles the
kernels without the autopilot's code for runs without one.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from ..navigation.signals import stack_navaids
from .encode import EncodedAutopilot


class AutopilotArrays(NamedTuple):
    """The autopilots of an ensemble, stacked along the members (first axis, index i)."""

    prm: np.ndarray  # (N, n_params) parameter vectors (layout.HEADER ...), zero-padded
    disc: np.ndarray  # (N, N_DISCRETE) discrete states, updated in place by the loop
    nav_prm: np.ndarray  # (N, n_aids, N_PARAMS) the navaids the radio modes read
    nav_noise: np.ndarray  # (N, n_channels, n_samples) their noise, zero-padded
    nav_dt: np.ndarray  # (N, n_channels) noise sample times [s]
    nav_count: np.ndarray  # (N, n_channels) int64 noise samples per channel


def stack_autopilots(
    encoded: Sequence[EncodedAutopilot], navaids: Sequence, noise_tables: Sequence
) -> AutopilotArrays:
    """Stack the members' encoded autopilots, their EncodedNavaids and the navaids' noise
    tables (fdc_cli.navigation.signals.noise_sequences, one per member) into AutopilotArrays.
    The discrete states are copies: the loop's updates leave `encoded` as it was."""
    n = len(encoded)
    width = max(len(e.params) for e in encoded)
    prm = np.zeros((n, width))
    for i, e in enumerate(encoded):
        prm[i, : len(e.params)] = e.params
    disc = np.array([e.discrete for e in encoded])
    nav_prm, nav_noise, nav_dt, nav_count = stack_navaids(navaids, noise_tables)
    return AutopilotArrays(prm, disc, nav_prm, nav_noise, nav_dt, nav_count)
