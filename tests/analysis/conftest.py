"""Fixtures for the trim, linearisation and modal-analysis tests."""

from __future__ import annotations

from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parents[1] / "data" / "fdc"


@pytest.fixture(scope="session")
def beaver():
    from fdc_cli import load_aircraft

    return load_aircraft("beaver")


@pytest.fixture(scope="session")
def fdc_lin():
    from fdc_cli.formats.fdc_files import read_fdc_linear_model

    return read_fdc_linear_model(DATA / "test.lin")
