"""Failure detection coverage and stimulation against what the FMM profile injected."""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.verify.results import Results
from tests.verify.simulated import DEG_PER_H, FMM, run, simulate

STIMULATION = """\
role: stimulation
segments:
  - {kind: static, duration: 200 s}
commands:
  - {at: 5 s, command: test}
  - {at: 190 s, command: measurement}
stimulation:
  - {start: 20 s, duration: 30 s, amplitude: 10 deg/h}
  - {start: 60 s, duration: 30 s, amplitude: 20 deg/h}
  - {start: 100 s, duration: 30 s, amplitude: 20.2 deg/h}
  - {start: 140 s, duration: 30 s, amplitude: 40 deg/h}
"""
SPEC = """\
requirements:
  - {id: COV, metric: failure-detection.coverage, limit: 50 %}
  - {id: COV-90, metric: failure-detection.coverage, limit: 90 %}
  - {id: COV-HIGH, metric: failure-detection.coverage, limit: 95 %}
  - {id: RES, metric: stimulation.resolution, limit: 0.5 deg/h}
  - {id: RES-TIGHT, metric: stimulation.resolution, limit: 0.1 deg/h}
  - {id: SSF, metric: stimulation.scale-factor-error, limit: 1 %}
"""


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> Results:
    folder = tmp_path_factory.mktemp("health")
    text = (FMM / "failures-and-modes.yaml").read_text(encoding="utf-8")
    failures = "".join(
        line + "\n" for line in text.splitlines() if not line.startswith(("#", "name:", "site:"))
    )
    campaign = simulate(folder, {"failures": failures, "stim": STIMULATION})
    return run(folder, SPEC, campaign)


def test_coverage_counts_the_undetected_injection(results: Results) -> None:
    found = results.requirement("COV")
    # the profile injects 4 failures on every axis and a 5th, undetected, on X: 12 of 13
    assert found.measured is not None
    assert found.measured.si == pytest.approx(12 / 13)
    assert found.verdict == "compliant"
    # 12 of 13 meets 90 %, but 13 trials bound the coverage above 68 % only (95 %, one-sided)
    assert results.requirement("COV-90").verdict == "partially-compliant"
    assert results.requirement("COV-HIGH").verdict == "non-compliant"


def test_stimulation_resolves_the_smallest_step_and_has_no_scale_factor_error(
    results: Results,
) -> None:
    resolution = results.requirement("RES")
    assert resolution.measured is not None
    assert resolution.measured.si == pytest.approx(0.2 * DEG_PER_H, rel=1e-6)
    assert resolution.verdict == "compliant"
    assert results.requirement("RES-TIGHT").verdict == "non-compliant"
    # the FMM adds the stimulus exactly: the error is noise, within 3 sigma of zero
    scale = results.requirement("SSF")
    assert scale.measured is not None and scale.measured.uncertainty_si is not None
    assert scale.measured.si < 3 * scale.measured.uncertainty_si + 1e-4
    assert scale.verdict == "compliant"


def test_without_failure_or_stimulation_records_it_says_so(tmp_path: Path) -> None:
    static = "role: static\nsegments:\n  - {kind: static, duration: 10 s}\n"
    results = run(tmp_path, SPEC, simulate(tmp_path, {"static": static}))
    assert "no failure record with injected failures" in results.requirement("COV").justification
    assert "no record with constant stimulation" in results.requirement("RES").justification
