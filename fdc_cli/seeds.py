"""Per-member random seeds of an ensemble, derived from the scenario seed (used by the
engine, the navigation-aid noise and campaign planning alike)."""

from __future__ import annotations

import numpy as np


def member_seeds(seed: int, n: int) -> list[int]:
    """Independent per-member seeds; a single run (n = 1) keeps the scenario seed itself, so
    member i of an ensemble equals a single run with seed member_seeds(seed, N)[i]."""
    if n == 1:
        return [int(seed)]
    return [int(s.generate_state(1)[0]) for s in np.random.SeedSequence(seed).spawn(n)]
