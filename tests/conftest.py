"""Shared test fixtures: paths of the project, the standard's text and the example specs."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "specs"
STANDARD_TEXT = ROOT.parent / "shared" / "ECSS-E-ST-60-21C.txt"


@pytest.fixture
def root() -> Path:
    return ROOT
