"""The members' encoded controllers stacked into the ControlArrays the loop receives."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .encode import EncodedControl
from .kernels import ControlArrays


def stack_controls(encoded: Sequence[EncodedControl]) -> ControlArrays:
    """Stack the members' controllers (same structure; parameters may differ). The discrete
    states are copies: the loop's updates leave `encoded` as it was."""
    first = encoded[0]

    def stacked(name: str) -> np.ndarray:
        return np.ascontiguousarray(np.array([getattr(e, name) for e in encoded], dtype=float))

    return ControlArrays(
        blocks=stacked("blocks"),
        wires=stacked("wires"),
        params=stacked("params"),
        ref_init=stacked("ref_init"),
        ref_pieces=stacked("ref_pieces"),
        ref_time=first.ref_time,
        ref_value=first.ref_value,
        actuators=stacked("actuators"),
        disc=stacked("disc"),
        period=float(first.sample_period),
        n_states=len(first.y0),
        late=int(first.late),
        steady=int(first.steady),
    )
