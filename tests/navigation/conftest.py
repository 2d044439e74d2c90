"""Helpers for the navigation tests: aids built from plain definitions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fdc_cli.navigation import NavaidsSection, encode_navaids

DEG = math.pi / 180.0
NM = 1852.0


def encode(definitions: dict, x0=None):
    """Encode {name: definition} (x0: the initial state, default zeros)."""
    section = NavaidsSection.model_validate(definitions)
    return encode_navaids(section, np.zeros(12) if x0 is None else np.asarray(x0, float))


def ils_row(**fields) -> np.ndarray:
    """Parameter vector of an ILS with its threshold at the origin (default heading 0)."""
    definition = {"type": "ils", "threshold": {"at": [0.0, 0.0]}, "runway_heading_deg": 0.0}
    definition.update(fields)
    return encode({"ILS": definition}).row("ILS")


def vor_row(**fields) -> np.ndarray:
    definition = {"type": "vor", "position": {"at": [0.0, 0.0]}, "course_deg": 0.0}
    definition.update(fields)
    return encode({"VOR": definition}).row("VOR")


@pytest.fixture
def runway():
    """An ILS with FDC's geometry, threshold at the origin, runway heading 0 (north)."""
    return ils_row()
