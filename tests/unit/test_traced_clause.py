"""Where a requirement traces when it names no clause (5.4.8.2b for warm-up values)."""

from __future__ import annotations

from pathlib import Path

from ecssgyro.spec.loader import load_spec

SPEC = Path(__file__).resolve().parents[2] / "specs" / "fog-geo-3axis.yaml"


def test_warm_up_bias_traces_to_the_warm_up_family_clause() -> None:
    spec = load_spec(SPEC).spec
    assert spec is not None
    by_id = {r.id: r for r in spec.requirements}
    assert by_id["GYR-WARM-030"].traced_clause == "5.4.8.2b.1"  # bias during warm-up
    assert by_id["GYR-BIAS-010"].traced_clause == by_id["GYR-BIAS-010"].metric_info.clause
    warm = by_id["GYR-WARM-010"]  # a warm-up metric of its own keeps its clause
    assert warm.traced_clause == warm.metric_info.clause
