"""Helpers for procedure tests: short FMM campaigns written in a test's tmp folder."""

from __future__ import annotations

import math
from pathlib import Path

from ecssgyro.data.campaign import Campaign, load_campaign
from ecssgyro.sim.run import simulate_campaign
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify
from ecssgyro.verify.results import Results
from tests.conftest import ROOT

FMM = ROOT / "specs" / "fmm"
ARCSEC = math.pi / 180 / 3600
DEG_PER_H = math.pi / 180 / 3600
PPM = 1e-6

SITE = "site: {name: Toulouse, latitude: 43.56 deg}\n"


def simulate(
    folder: Path,
    profiles: dict[str, str],
    *,
    model: Path | str = FMM / "astrix120-fog.yaml",
    units: int = 1,
    seed: int = 5,
) -> Path:
    """Write the profiles (name -> YAML body without the site), simulate, return campaign."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, body in profiles.items():
        path = folder / f"{name}.yaml"
        path.write_text(f"name: {name}\n{SITE}{body}", encoding="utf-8")
        paths.append(path)
    model_path = Path(model)
    simulate_campaign(model_path, paths, folder / "out", units=units, seed=seed, formats=("npz",))
    return folder / "out" / "campaign.yaml"


def model_variant(folder: Path, replacements: dict[str, str], base: str = "astrix120-fog") -> Path:
    """A copy of an FMM model with some lines replaced (to make a term observable)."""
    text = (FMM / f"{base}.yaml").read_text(encoding="utf-8")
    for old, new in replacements.items():
        assert old in text, old
        text = text.replace(old, new)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{base}-variant.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def run(folder: Path, spec_text: str, campaign: Path) -> Results:
    spec = folder / "spec.yaml"
    spec.write_text(
        'ecssgyro: 1\ndocument: {id: T, issue: "1"}\n'
        "defaults: {performance_type: max, statistical_interpretation: temporal,"
        " verification: [test]}\n" + spec_text,
        encoding="utf-8",
    )
    return verify(load_spec(spec), campaign)


def truth(campaign: Path) -> Campaign:
    return load_campaign(campaign)
