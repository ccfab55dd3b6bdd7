"""PSD template, integrated PSD and integrated angle noise against the FMM's drawn ARW.

Closed forms (DESIGN.md): white rate noise N has the one-sided PSD 2 N^2, so its RMS over a
band [f1, f2] is N sqrt(2 (f2 - f1)), and its angle over a period P spreads by N sqrt(P).
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from ecssgyro.verify.results import Results
from tests.verify.simulated import run, simulate, truth

STATIC = "role: static\nsegments:\n  - {kind: static, duration: 1200 s}\n"
# N = 0.002 deg/sqrt(h) of ARW is 0.12 deg/h/sqrt(Hz): a PSD of 0.0144 (deg/h)^2/Hz
SPEC = """\
requirements:
  - id: PSD
    metric: noise.psd-template
    points:
      - {frequency: 0.01 Hz, psd: 0.1 (deg/h)^2/Hz}
      - {frequency: 1 Hz, psd: 0.1 (deg/h)^2/Hz}
  - id: PSD-TIGHT
    metric: noise.psd-template
    points:
      - {frequency: 0.01 Hz, psd: 0.005 (deg/h)^2/Hz}
      - {frequency: 1 Hz, psd: 0.005 (deg/h)^2/Hz}
  - {id: IPSD, metric: noise.integrated-psd, limit: 1 deg/h, band: [0.1 Hz, 1 Hz]}
  - {id: INT, metric: noise.integrated, limit: 1 arcsec, period: 10 s}
  - {id: RRW, metric: noise.rrw, limit: 5 deg/h/sqrt(h)}
"""


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return simulate(tmp_path_factory.mktemp("noise"), {"static": STATIC}, units=2, seed=17)


@pytest.fixture(scope="module")
def results(campaign: Path) -> Results:
    return run(campaign.parent.parent, SPEC, campaign)


def _arw(campaign: Path, serial: str) -> float:
    unit = next(u for u in truth(campaign).units if u.serial == serial)
    return max(abs(a["arw"]) for a in unit.truth["axes"])  # type: ignore[index,union-attr]


def test_psd_template_verdicts_follow_the_arw(results: Results, campaign: Path) -> None:
    assert results.requirement("PSD").verdict == "compliant"
    tight = results.requirement("PSD-TIGHT")
    assert tight.verdict == "non-compliant"
    assert tight.measured is not None and tight.worst_unit is not None
    # the flat part sits at 2 N^2; the deciding value is the largest lower bound of the
    # bands' joint interval, which lies under the true PSD (with 68 % for all bands at once)
    # and, in the wide high-frequency bands, within a few per cent of it. The largest lower
    # bound of ~100 single bins read up to 1.8 x the level.
    deg_per_h = math.pi / 180 / 3600
    white = 2 * _arw(campaign, tight.worst_unit) ** 2 / (0.005 * deg_per_h**2)
    assert 0.85 * white < tight.measured.si < 1.15 * white


def test_integrated_psd_and_angle_noise_match_the_closed_forms(
    results: Results, campaign: Path
) -> None:
    for requirement, closed_form, tolerance in (
        ("IPSD", lambda n: n * math.sqrt(2 * 0.9), 0.1),
        ("INT", lambda n: n * math.sqrt(10.0), 0.15),
    ):
        found = results.requirement(requirement)
        assert found.verdict == "compliant"
        for unit in found.per_unit:
            expected = closed_form(_arw(campaign, unit.unit))
            assert unit.value.si == pytest.approx(expected, rel=tolerance)


def test_a_k_the_adev_cannot_show_is_bounded_with_theo1_and_the_verdict_says_so(
    results: Results,
) -> None:
    """20 min static: the ADEV to T/9 cannot show the model's RRW; the fit extended by Theo1
    bounds it, and the verdict names the estimator and how far it read."""
    found = results.requirement("RRW")
    assert found.verdict == "compliant"
    assert "extended by Theo1 to tau = " in found.justification
    for record in found.records:
        assert record.kernel.endswith("extended by total_deviation.theo1")
        reach = record.parameters["theo1_tau_max_s"]
        assert reach > 2.5 * record.parameters["tau_range_s"][1]


def test_without_static_records_the_noise_is_not_verified(tmp_path: Path) -> None:
    sine = (
        "role: sine\nsegments:\n"
        "  - {kind: sine, amplitude: 1 deg/s, frequency: 1 Hz, duration: 5 s}\n"
    )
    results = run(tmp_path, SPEC, simulate(tmp_path, {"sine": sine}))
    for requirement in ("PSD", "IPSD", "INT"):
        found = results.requirement(requirement)
        assert found.verdict == "not-verified"
        assert "no static record" in found.justification
