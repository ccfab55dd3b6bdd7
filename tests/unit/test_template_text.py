"""A template requirement reads as its points wherever the spec is printed (data sheet,
ReqIF.Text), instead of 'not specified'."""

from __future__ import annotations

from pathlib import Path

from ecssgyro.io.reqif.export import requirement_text
from ecssgyro.report.texts import specified_text
from ecssgyro.spec.loader import load_spec

EXAMPLE = Path(__file__).resolve().parents[2] / "specs" / "fog-geo-3axis.yaml"


def test_templates_read_as_their_points() -> None:
    loaded = load_spec(EXAMPLE)
    spec = loaded.spec
    by_id = {r.id: r for r in spec.requirements}
    adev = specified_text(spec, by_id["GYR-NOISE-010"])
    assert adev.startswith("ADEV ≤ 0.2 deg/h at 1 s; ADEV ≤ 0.07 deg/h at 10 s")
    assert specified_text(spec, by_id["GYR-NOISE-020"]).startswith("PSD ≤ 0.04 ")
    assert specified_text(spec, by_id["GYR-AA-010"]) == (
        "at Fr/16: phase lag ≤ 6 deg; at Fr: gain ≥ -3 dB; at 6.25 Fr: gain ≤ -14 dB"
    )
    assert "not specified" not in requirement_text(spec, by_id["GYR-AA-010"])
