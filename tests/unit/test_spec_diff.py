"""Spec issues compared: limits tightened or relaxed along their bound in SI, the verdicts a
change reaches, and the ids `verify --only` takes. Expected values are worked out by hand
from the texts of the tests, not from the code's earlier output."""

from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

import pytest

from ecssgyro.core.quantities import TBS, Quantity, Range
from ecssgyro.core.units import si_value
from ecssgyro.report.diff import diff_view
from ecssgyro.spec.diff import SpecDiff, along_bound, diff_specs, range_direction
from ecssgyro.spec.loader import LoadedSpec, load_spec
from ecssgyro.verify.results import Results
from tests.conftest import SPECS

OLD = SPECS / "fog-geo-3axis-2.0.yaml"
NEW = SPECS / "fog-geo-3axis.yaml"


def q(text: str, dimension: str) -> Quantity:
    return Quantity(text, si_value(text, dimension), dimension)


@pytest.mark.parametrize(
    ("old", "new", "dimension", "bound", "direction", "ratio"),
    [
        # upper bounds: a smaller limit asks more
        ("1 deg/h", "3600 deg/h", "angular rate", "upper", "relaxed", 3600.0),
        ("3600 deg/h", "1 deg/h", "angular rate", "upper", "tightened", 1 / 3600),
        # 1e-5 deg/s = 0.036 deg/h: relaxed by 3.6 although the number is smaller
        ("0.01 deg/h", "1e-5 deg/s", "angular rate", "upper", "relaxed", 3.6),
        # 1 arcsec/s = 1/3600 deg/s = 1 deg/h: the same limit in other units
        ("1 deg/h", "1 arcsec/s", "angular rate", "upper", "rewritten", 1.0),
        ("100 ppm", "0.01 %", "ratio", "upper", "rewritten", 1.0),
        (
            "0.003 deg/sqrt(h)",
            "0.004 deg/sqrt(h)",
            "angular random walk",
            "upper",
            "relaxed",
            4 / 3,
        ),
        # lower bounds (a bandwidth): a larger limit asks more
        ("8 Hz", "10 Hz", "frequency", "lower", "tightened", 1.25),
        ("10 Hz", "0.008 kHz", "frequency", "lower", "relaxed", 0.8),
    ],
)
def test_direction_follows_the_bound_in_si(
    old: str, new: str, dimension: str, bound: str, direction: str, ratio: float
) -> None:
    found, found_ratio = along_bound(q(old, dimension), q(new, dimension), bound)
    assert found == direction
    assert found_ratio is not None and math.isclose(found_ratio, ratio, rel_tol=1e-9)


def test_open_and_specified_limits() -> None:
    assert along_bound(TBS, q("1 deg/h", "angular rate"), "upper")[0] == "specified"
    assert along_bound(q("1 deg/h", "angular rate"), TBS, "upper")[0] == "opened"


def test_range_direction() -> None:
    def r(low: str, high: str) -> Range:
        return Range(q(low, "temperature"), q(high, "temperature"))

    base = r("-20 degC", "60 degC")
    assert range_direction(base, r("-25 degC", "60 degC")) == "widened"
    assert range_direction(base, r("-10 degC", "50 degC")) == "narrowed"
    assert range_direction(base, r("-10 degC", "70 degC")) == "moved"
    assert range_direction(base, r("253.15 K", "333.15 K")) == "rewritten"


def test_the_shipped_issues_differ_as_their_header_says() -> None:
    """Issue 2.0's comment lists what 2.1 changed: three limits tightened (one of them a lower
    bound), one restated in other units, the stimulation clause made applicable and one
    requirement added."""
    diff = diff_specs(load_spec(OLD), load_spec(NEW))
    by_id = {entry.id: entry for entry in diff.requirements}
    assert set(by_id) == {
        "GYR-BIAS-010",
        "GYR-NOISE-050",
        "GYR-BW-010",
        "GYR-SF-010",
        "GYR-STIM-020",
        "GYR-BW-020",
        "GYR-BW-030",
    }
    limits = {rid: e.changes[0] for rid, e in by_id.items() if e.status == "changed"}
    assert {rid: c.direction for rid, c in limits.items()} == {
        "GYR-BIAS-010": "tightened",
        "GYR-NOISE-050": "tightened",
        "GYR-BW-010": "tightened",
        "GYR-SF-010": "rewritten",
    }
    assert limits["GYR-BIAS-010"].ratio == pytest.approx(0.01 / 0.015)
    assert not limits["GYR-SF-010"].affects_verdict
    assert {by_id[rid].status for rid in ("GYR-STIM-020", "GYR-BW-020", "GYR-BW-030")} == {"added"}
    (tailoring,) = diff.tailoring
    assert tailoring.clause == "5.4.13.1a" and tailoring.affects_verdict
    assert diff.to_verify() == (
        "GYR-BIAS-010",
        "GYR-NOISE-050",
        "GYR-BW-010",
        "GYR-BW-020",
        "GYR-BW-030",
        "GYR-STIM-010",
        "GYR-STIM-020",
    )
    # verify --only takes ids of the spec it verifies: every one is in the new issue
    assert set(diff.to_verify()) <= {r.id for r in diff.new.requirements}


def test_an_issue_against_itself_has_no_difference() -> None:
    diff = diff_specs(load_spec(NEW), load_spec(NEW))
    assert diff.unchanged and diff.to_verify() == ()


BASE = """\
ecssgyro: 1
document: {id: T-1, issue: "1"}
defaults: {performance_type: max, confidence_level: 95 %, conditions: eol, verification: [test]}
ensemble: {description: two units, sensors: 2}
conditions:
  eol: {life: EOL, temperature_range: [-20 degC, 60 degC]}
  bol: {life: BOL}
requirements:
  - {id: R-ARW, metric: noise.arw, limit: 0.003 deg/sqrt(h)}
  - {id: R-BIAS, metric: bias.stability, limit: 0.005 deg/h, period: 24 h, conditions: bol}
  - id: R-ADEV
    metric: noise.adev-template
    points: [{tau: 1 s, adev: 0.2 deg/h}, {tau: 100 s, adev: 0.02 deg/h}]
  - {id: R-DOC, metric: failure-detection.coverage, limit: 90 %, verification: [analysis]}
  - {id: R-OLD, metric: start-up.duration, limit: 5 s}
tailoring: []
"""


def _loaded(tmp_path: Path, name: str, text: str) -> LoadedSpec:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return load_spec(path)


def _diff(tmp_path: Path, *edits: tuple[str, str]) -> SpecDiff:
    new = BASE
    for before, after in edits:
        assert before in new, before
        new = new.replace(before, after)
    return diff_specs(_loaded(tmp_path, "old.yaml", BASE), _loaded(tmp_path, "new.yaml", new))


def test_a_changed_default_changes_every_requirement_that_takes_it(tmp_path: Path) -> None:
    diff = _diff(tmp_path, ("performance_type: max,", "performance_type: 1-sigma,"))
    changed = {
        e.id for e in diff.requirements if any(c.aspect == "performance type" for c in e.changes)
    }
    assert changed == {"R-ARW", "R-BIAS", "R-ADEV", "R-DOC", "R-OLD"}
    (section,) = diff.sections
    assert section.path == "defaults.performance_type"


def test_confidence_raised_is_tightened(tmp_path: Path) -> None:
    diff = _diff(tmp_path, ("confidence_level: 95 %", "confidence_level: 99.7 %"))
    change = next(c for c in diff.requirements[0].changes if c.aspect == "confidence level")
    assert change.direction == "tightened"
    assert (change.old, change.new) == (pytest.approx(0.95), pytest.approx(0.997))


def test_a_changed_condition_set_reaches_the_requirements_under_it(tmp_path: Path) -> None:
    diff = _diff(tmp_path, ("[-20 degC, 60 degC]", "[-25 degC, 60 degC]"))
    (section,) = diff.sections
    assert section.path == "conditions.eol.temperature_range"
    # R-BIAS holds under 'bol': the change does not reach it
    assert set(section.reaches) == {"R-ARW", "R-ADEV", "R-DOC", "R-OLD"}
    assert "R-BIAS" not in diff.to_verify()
    arw = next(e for e in diff.requirements if e.id == "R-ARW")
    assert "temperature_range" in arw.changes[0].detail


def test_the_ensemble_reaches_the_verdicts_on_test_values_only(tmp_path: Path) -> None:
    diff = _diff(tmp_path, ("sensors: 2", "sensors: 4"))
    assert set(diff.to_verify()) == {"R-ARW", "R-BIAS", "R-ADEV", "R-OLD"}  # not R-DOC


def test_template_points_and_removed_requirements(tmp_path: Path) -> None:
    diff = _diff(
        tmp_path,
        (
            "{tau: 100 s, adev: 0.02 deg/h}",
            "{tau: 100 s, adev: 0.03 deg/h}, {tau: 1000 s, adev: 0.01 deg/h}",
        ),
        ("  - {id: R-OLD, metric: start-up.duration, limit: 5 s}\n", ""),
    )
    adev = next(e for e in diff.requirements if e.id == "R-ADEV")
    by_aspect = {c.aspect: c for c in adev.changes}
    relaxed = by_aspect["point at 100 s: adev"]
    assert relaxed.direction == "relaxed" and relaxed.ratio == pytest.approx(1.5)
    assert by_aspect["point at 1000 s"].direction == "tightened"  # a new constraint
    removed = next(e for e in diff.requirements if e.id == "R-OLD")
    assert removed.status == "removed"
    assert "R-OLD" not in diff.to_verify()  # verify --only refuses ids the spec lacks
    assert diff.coverage.traced_lost == ("4.3.1a",)


def test_editorial_changes_reach_no_verdict(tmp_path: Path) -> None:
    diff = _diff(
        tmp_path,
        # 1 deg/sqrt(h) = 1/60 deg/sqrt(s): 0.003 deg/sqrt(h) is 5e-5 deg/sqrt(s)
        ("limit: 0.003 deg/sqrt(h)}", "limit: 5e-5 deg/sqrt(s), title: Angle random walk}"),
    )
    (entry,) = diff.requirements
    assert [(c.aspect, c.direction) for c in entry.changes] == [
        ("limit", "rewritten"),
        ("title", "specified"),
    ]
    assert diff.to_verify() == ()


def test_tailoring_out_reaches_the_requirements_tracing_there(tmp_path: Path) -> None:
    diff = _diff(
        tmp_path,
        (
            "tailoring: []",
            "tailoring:\n  - {clause: 4.3.1a, status: not-applicable, rationale: none needed}",
        ),
    )
    (entry,) = diff.tailoring
    assert entry.requirements == ("R-OLD",)
    assert diff.to_verify() == ("R-OLD",)


def _results_file(tmp_path: Path, spec_file: Path, ids: list[str]) -> Path:
    digest = hashlib.sha256(spec_file.read_bytes()).hexdigest()
    data = {
        "tool": "ecssgyro test",
        "spec": {"path": str(spec_file), "sha256": digest, "id": "T-1", "issue": "1"},
        "campaign": {"path": "campaign/campaign.yaml", "sha256": "0" * 64},
        "summary": {"compliant": len(ids)},
        "requirements": [
            {
                "id": rid,
                "clause": "4.3.1a",
                "metric": "x",
                "title": "x",
                "methods": ["test"],
                "verdict": "compliant",
                "justification": "hand-written",
            }
            for rid in ids
        ],
        "clauses": [],
    }
    path = tmp_path / "results.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def test_results_say_which_verdicts_no_longer_hold(tmp_path: Path) -> None:
    old = _loaded(tmp_path, "old.yaml", BASE)
    text = BASE.replace("limit: 0.003 deg/sqrt(h)", "limit: 0.002 deg/sqrt(h)").replace(
        "  - {id: R-OLD, metric: start-up.duration, limit: 5 s}\n",
        "  - {id: R-NEW, metric: warm-up.duration, limit: 15 min}\n",
    )
    new = _loaded(tmp_path, "new.yaml", text)
    results_path = _results_file(tmp_path, old.path, ["R-ARW", "R-BIAS", "R-OLD"])
    results = Results.model_validate_json(results_path.read_text(encoding="utf-8"))
    sha = {p: hashlib.sha256(p.read_bytes()).hexdigest() for p in (old.path, new.path)}
    view = diff_view(
        diff_specs(old, new),
        old.path,
        new.path,
        old_sha256=sha[old.path],
        new_sha256=sha[new.path],
        results=results,
        results_path=results_path,
    )
    standing = {v.id: v.standing for v in view.verdicts}
    assert standing == {"R-ARW": "invalidated", "R-BIAS": "stands", "R-OLD": "removed"}
    assert view.to_verify == ("R-ARW", "R-NEW")
    assert view.warnings == ()
    # the same results read against the new issue as the old one: said, not hidden
    swapped = diff_view(
        diff_specs(old, new),
        old.path,
        new.path,
        old_sha256=sha[new.path],
        new_sha256=sha[old.path],
        results=results,
    )
    assert any("new issue" in w for w in swapped.warnings)


def test_a_modified_clause_text_is_reported_but_reaches_no_verdict(tmp_path: Path) -> None:
    entry = "  - {clause: 4.3.1a, status: modified, text: TEXT, rationale: agreed at SRR}"
    old = BASE.replace("tailoring: []", "tailoring:\n" + entry.replace("TEXT", "within 5 s"))
    new = BASE.replace("tailoring: []", "tailoring:\n" + entry.replace("TEXT", "within 8 s"))
    diff = diff_specs(_loaded(tmp_path, "old.yaml", old), _loaded(tmp_path, "new.yaml", new))
    (tailoring,) = diff.tailoring
    assert [(c.aspect, c.old, c.new) for c in tailoring.changes] == [
        ("text", "within 5 s", "within 8 s")
    ]
    assert not tailoring.affects_verdict and diff.to_verify() == ()
