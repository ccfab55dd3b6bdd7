"""A small simulated campaign to damage, and helpers to damage copies of it."""

from __future__ import annotations

import re
import shutil
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from ecssgyro.sim.run import simulate_campaign
from tests.conftest import ROOT

FMM = ROOT / "specs" / "fmm"

STATIC = """\
name: static
role: static
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 600 s}
"""

SPEC = """\
ecssgyro: 1
document: {id: TEST-RELIABILITY, issue: "1"}
defaults: {performance_type: max, statistical_interpretation: temporal, verification: [test]}
requirements:
  - {id: ARW, metric: noise.arw, limit: 0.01 deg/sqrt(h)}
"""


@pytest.fixture(scope="session")
def pristine(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """campaign.yaml of one Astrix 120 unit (three axes, raw and filtered) through 600 s."""
    folder = tmp_path_factory.mktemp("pristine")
    profile = folder / "static.yaml"
    profile.write_text(STATIC, encoding="utf-8")
    simulate_campaign(
        FMM / "astrix120-fog.yaml", [profile], folder / "out", seed=3, formats=("npz",)
    )
    (folder / "spec.yaml").write_text(SPEC, encoding="utf-8")
    return folder / "out" / "campaign.yaml"


@pytest.fixture()
def spec_file(pristine: Path) -> Path:
    return pristine.parent.parent / "spec.yaml"


Copier = Callable[..., Path]


@pytest.fixture()
def damaged(pristine: Path, tmp_path: Path) -> Copier:
    """A copy of the campaign to damage; `hashes=False` drops the SHA-256 lines (a measured
    campaign written by hand), so that the other checks meet the damage."""

    def copy(*, hashes: bool = True) -> Path:
        target = tmp_path / "campaign"
        shutil.copytree(pristine.parent, target)
        campaign = target / "campaign.yaml"
        if not hashes:
            text = re.sub(r"\n *sha256: [0-9a-f]{64}", "", campaign.read_text(encoding="utf-8"))
            campaign.write_text(text, encoding="utf-8")
        return campaign

    return copy


def rewrite_npz(path: Path, change: Callable[[dict[str, np.ndarray]], None]) -> None:
    """Load every column of a record, let `change` edit them, save under the same name."""
    with np.load(path) as data:
        columns = {name: data[name] for name in data.files}
    change(columns)
    with path.open("wb") as handle:
        np.savez(handle, **columns)


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}
