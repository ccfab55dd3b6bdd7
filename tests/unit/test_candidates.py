"""Candidates' data sheets against a spec: outcomes and margins against hand-worked values, and
"unknown" wherever the sheet gives no figure or one quoted otherwise."""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.core.errors import SpecError
from ecssgyro.spec.candidates import CandidateSheet, load_candidate
from ecssgyro.spec.compare import Answer, Candidate, compare
from ecssgyro.spec.loader import load_spec
from tests.conftest import SPECS

SPEC = """\
ecssgyro: 1
document: {id: T-1, issue: "1"}
defaults: {performance_type: max, confidence_level: 95 %, conditions: eol, verification: [test]}
ensemble: {description: two units, sensors: 2, eol: {lifetime: 15 year}}
conditions:
  eol: {life: EOL}
requirements:
  - {id: R-ARW, metric: noise.arw, limit: 0.003 deg/sqrt(h)}
  - {id: R-BW, metric: output.bandwidth, limit: 10 Hz, output: rate}
  - {id: R-BIAS, metric: bias.compensated, limit: 0.01 deg/h, observation_time: 100 s}
  - {id: R-STAB, metric: bias.stability, limit: 0.005 deg/h, period: 24 h,
     performance_type: peak-to-peak}
  - {id: R-ADEV, metric: noise.adev-template, points: [{tau: 1 s, adev: 0.2 deg/h}]}
  - {id: R-Q, metric: output.quantisation, limit: 0.05 arcsec, output: rate}
  - {id: R-FD, metric: failure-detection.coverage, limit: 90 %, clause: 5.4.12.1a}
tailoring:
  - {clause: 5.4.12.1a, status: not-applicable, rationale: no failure detection on this unit}
"""

SHEET = """\
ecssgyro_datasheet: 1
source: hand-written for the test
product: {name: Test unit}
performances: {life: EOL, lifetime: 18 year}
figures:
"""


def _answers(tmp_path: Path, figures: str, spec: str = SPEC) -> dict[str, Answer]:
    (tmp_path / "spec.yaml").write_text(spec, encoding="utf-8")
    sheet = tmp_path / "sheet.yaml"
    sheet.write_text(SHEET + figures, encoding="utf-8")
    comparison = compare(
        load_spec(tmp_path / "spec.yaml").spec, [Candidate(sheet, load_candidate(sheet))]
    )
    return {row.requirement.id: row.answers[0] for row in comparison.rows}


def _figure(metric: str, value: str, **more: str) -> str:
    extra = "".join(f", {key}: {text}" for key, text in more.items())
    return f"  - {{metric: {metric}, value: {value}, source: test{extra}}}\n"


def test_margin_of_an_upper_bound_in_the_limits_unit(tmp_path: Path) -> None:
    # 0.003 - 0.002 = 0.001 deg/sqrt(h), a third of the limit
    answer = _answers(tmp_path, _figure("noise.arw", "0.002 deg/sqrt(h)", performance_type="max"))[
        "R-ARW"
    ]
    assert answer.outcome == "meets"
    assert answer.value == pytest.approx(0.002)
    assert answer.margin == pytest.approx(0.001)
    assert answer.margin_percent == pytest.approx(100 / 3)


def test_a_figure_in_other_units_is_compared_in_si(tmp_path: Path) -> None:
    # 5e-5 deg/sqrt(s) = 0.003 deg/sqrt(h) exactly (1 deg/sqrt(h) = 1/60 deg/sqrt(s)): meets at 0
    arw = _figure("noise.arw", "5e-5 deg/sqrt(s)", performance_type="max")
    # 5e-6 deg/s = 0.018 deg/h: misses 0.01 deg/h by 0.008 deg/h, 80 % of the limit
    bias = _figure(
        "bias.compensated", "5e-6 deg/s", performance_type="max", observation_time="100 s"
    )
    answers = _answers(tmp_path, arw + bias)
    assert answers["R-ARW"].outcome == "meets"
    assert answers["R-ARW"].margin == pytest.approx(0.0, abs=1e-12)
    assert answers["R-BIAS"].outcome == "fails"
    assert answers["R-BIAS"].value == pytest.approx(0.018)
    assert answers["R-BIAS"].margin == pytest.approx(-0.008)
    assert answers["R-BIAS"].margin_percent == pytest.approx(-80.0)


@pytest.mark.parametrize(
    ("value", "outcome", "margin", "percent"),
    [
        ("12 Hz", "meets", 2.0, 20.0),
        ("8 Hz", "fails", -2.0, -20.0),
        ("0.01 kHz", "meets", 0.0, 0.0),
    ],
)
def test_a_lower_bound_is_met_from_above(
    tmp_path: Path, value: str, outcome: str, margin: float, percent: float
) -> None:
    figure = _figure("output.bandwidth", value, performance_type="max", output="rate")
    answer = _answers(tmp_path, figure)["R-BW"]
    assert answer.outcome == outcome
    assert answer.margin == pytest.approx(margin, abs=1e-9)
    assert answer.margin_percent == pytest.approx(percent, abs=1e-9)


def test_the_worst_of_several_fitting_figures_decides(tmp_path: Path) -> None:
    figures = "".join(
        _figure("noise.arw", v, performance_type="max")
        for v in ("0.002 deg/sqrt(h)", "0.004 deg/sqrt(h)")
    )
    answer = _answers(tmp_path, figures)["R-ARW"]
    assert answer.outcome == "fails" and answer.value == pytest.approx(0.004)


@pytest.mark.parametrize(
    ("figure", "requirement", "reason"),
    [
        ("", "R-ARW", "no figure of angular random walk N"),
        (
            _figure("noise.arw", "0.002 deg/sqrt(h)", performance_type="typical"),
            "R-ARW",
            "the sheet gives typical, the requirement asks max",
        ),
        (
            _figure("noise.arw", "0.002 deg/sqrt(h)"),
            "R-ARW",
            "the sheet gives no performance type, the requirement asks max",
        ),
        (
            _figure("noise.arw", "0.002 deg/sqrt(h)", performance_type="max", life="BOL"),
            "R-ARW",
            "the requirement is at EOL, the sheet at BOL",
        ),
        (
            _figure(
                "noise.arw", "0.002 deg/sqrt(h)", performance_type="max", confidence_level="99.7 %"
            ),
            "R-ARW",
            "the sheet states 99.7 % confidence, the requirement 95 %",
        ),
        (
            _figure("bias.stability", "0.001 deg/h", performance_type="peak-to-peak"),
            "R-STAB",
            "the sheet does not state the period (the requirement: 24 h)",
        ),
        (
            _figure("bias.stability", "0.001 deg/h", performance_type="peak-to-peak", period="1 h"),
            "R-STAB",
            "the sheet quotes it at period 1 h, the requirement at 24 h",
        ),
        (
            _figure("output.quantisation", "0.01 deg/s", performance_type="max", output="rate"),
            "R-Q",
            "the figure is angular rate, the limit angle",
        ),
        ("", "R-ADEV", "a template: no single data sheet figure answers it"),
    ],
)
def test_unknown_says_why(tmp_path: Path, figure: str, requirement: str, reason: str) -> None:
    answer = _answers(tmp_path, figure or "  []\n")[requirement]
    assert answer.outcome == "unknown"
    assert reason in answer.reason
    assert answer.margin is None and answer.value is None


def test_a_performance_type_left_open_is_unknown(tmp_path: Path) -> None:
    spec = SPEC.replace("performance_type: max,", "performance_type: TBS,")
    figure = _figure("noise.arw", "0.002 deg/sqrt(h)", performance_type="max")
    answer = _answers(tmp_path, figure, spec)["R-ARW"]
    assert answer.outcome == "unknown"
    assert answer.reason.startswith("the requirement states no performance type")


def test_a_condition_in_other_units_still_fits(tmp_path: Path) -> None:
    # 1 day is the 24 h the requirement states: compared, 0.004 under 0.005 deg/h by 0.001
    figure = _figure(
        "bias.stability", "0.004 deg/h", performance_type="peak-to-peak", period="1 day"
    )
    answer = _answers(tmp_path, figure)["R-STAB"]
    assert answer.outcome == "meets" and answer.margin == pytest.approx(0.001)


def test_an_eol_of_a_shorter_life_is_unknown(tmp_path: Path) -> None:
    spec = SPEC.replace("lifetime: 15 year", "lifetime: 20 year")
    figure = _figure("noise.arw", "0.002 deg/sqrt(h)", performance_type="max")
    answer = _answers(tmp_path, figure, spec)["R-ARW"]
    assert answer.outcome == "unknown"
    assert answer.reason == "the sheet's EOL is at 18 year, the spec's at 20 year"


def test_tailored_out_is_not_applicable(tmp_path: Path) -> None:
    assert _answers(tmp_path, "  []\n")["R-FD"].outcome == "not-applicable"


def test_the_shipped_candidates_against_the_geo_spec() -> None:
    """Astrix 120-class: ARW 0.002 against 0.003 deg/sqrt(h) (a third of margin) and the SF
    figure 100 ppm against 100 ppm (met at zero margin); its bias figure names no period, so
    the 24 h stability is unknown. The STIM300-class sheet quotes an EOL of 5 years against
    the spec's 15.5: every figure of it is unknown. The FOG's bias figure is a max, the
    24 h stability a peak-to-peak: unknown."""
    spec = load_spec(SPECS / "fog-geo-3axis.yaml").spec
    paths = sorted((SPECS / "candidates").glob("*.yaml"))
    comparison = compare(spec, [Candidate(p, load_candidate(p)) for p in paths])
    names = [c.name for c in comparison.candidates]
    fog = names.index("Astrix 120-class three-axis FOG (example)")
    mems = names.index("STIM300-class MEMS rate sensor unit (example)")
    rows = {row.requirement.id: row for row in comparison.rows}
    assert rows["GYR-NOISE-050"].answers[fog].margin_percent == pytest.approx(100 / 3)
    assert rows["GYR-SF-010"].answers[fog].outcome == "meets"
    assert rows["GYR-SF-010"].answers[fog].margin == pytest.approx(0.0, abs=1e-9)
    assert rows["GYR-BIAS-080"].answers[fog].reason == (
        "the sheet gives max, the requirement asks peak-to-peak"
    )
    assert comparison.counts(fog)["meets"] == 2
    assert comparison.counts(mems) == {
        "meets": 0,
        "fails": 0,
        "unknown": len(spec.requirements),
        "not-applicable": 0,
    }
    assert "5 year" in rows["GYR-NOISE-050"].answers[mems].reason


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "ecssgyro_datasheet: 1\nsource: x\nproduct: {name: y}\nfigures:\n"
            "  - {metric: noise.arv, value: 1 deg/sqrt(h), source: z}\n",
            "did you mean 'noise.arw'",
        ),
        (
            "ecssgyro_datasheet: 1\nsource: x\nproduct: {name: y}\nfigures:\n"
            "  - {metric: noise.arw, value: 1 deg/h, source: z}\n",
            "angular random walk is expected",
        ),
        (
            "ecssgyro_datasheet: 1\nsource: x\nproduct: {name: y}\nfigures:\n"
            "  - {metric: noise.arw, value: 1 deg/sqrt(h)}\n",
            "missing 'source'",
        ),
    ],
)
def test_bad_sheets_are_one_error_at_their_line(tmp_path: Path, text: str, message: str) -> None:
    sheet = tmp_path / "bad.yaml"
    sheet.write_text(text, encoding="utf-8")
    with pytest.raises(SpecError) as raised:
        load_candidate(sheet)
    line = str(raised.value)
    assert "\n" not in line
    assert f"{sheet}:5:" in line
    assert message in line


def test_a_spec_given_as_a_sheet_is_named_so() -> None:
    with pytest.raises(SpecError) as raised:
        load_candidate(SPECS / "fog-geo-3axis.yaml")
    assert "is fog-geo-3axis.yaml a candidate data sheet?" in str(raised.value)


def test_the_sheet_model_refuses_tbs_in_a_figure() -> None:
    with pytest.raises(ValueError):
        CandidateSheet.model_validate(
            {
                "ecssgyro_datasheet": 1,
                "source": "x",
                "product": {"name": "y"},
                "figures": [{"metric": "bias.stability", "value": "TBS", "source": "z"}],
            }
        )
