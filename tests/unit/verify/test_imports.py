"""Every verification module imports on its own, in a fresh interpreter (no import cycles)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

VERIFY = Path(__file__).resolve().parents[3] / "ecssgyro" / "verify"
MODULES = sorted(p.stem for p in VERIFY.glob("*.py") if p.stem != "__init__")


@pytest.mark.parametrize("module", MODULES)
def test_module_imports_first(module: str) -> None:
    run = subprocess.run(
        [sys.executable, "-c", f"import ecssgyro.verify.{module}"], capture_output=True, text=True
    )
    assert run.returncode == 0, run.stderr.strip().splitlines()[-1]
