"""The Annex B data sheet view: every field of Figure B-1, values as the spec wrote them."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from ecssgyro.core.errors import SpecError, UsageError
from ecssgyro.io.html import render_html
from ecssgyro.io.pdf import render_pdf, view_json
from ecssgyro.report.datasheet import datasheet_view
from ecssgyro.report.texts import NOT_GIVEN, NOT_SPECIFIED
from ecssgyro.report.views import MeasuredValue
from ecssgyro.spec.loader import load_spec
from tests.conftest import SPECS
from tests.unit.report_helpers import edited_spec, tiny_png

FIGURE_B1_IDENTITY = [
    "Name",
    "Configuration",
    "Specification",
    "Interface",
    "Power",
    "Voltage",
    "Output frequency",
    "Operating temperature",
    "Mass",
    "Dimensions",
]
FIGURE_B1_PERFORMANCE = {
    "Noise": ["ARW", "AWN", "RRW", "Rate flicker"],
    "Bias": ["stability", "sensitivity", "repeatability"],
    "Scale factor": ["linearity", "stability", "sensitivity", "repeatability"],
    "Misalignment": ["stability", "sensitivity", "repeatability"],
}
FIGURE_B1_FEATURES = [
    "Lifetime",
    "Bandwidth",
    "Environments tested",
    "Flight experience",
    "Measurement range and quantisation",
    "Failure detection",
    "Start-up and warm-up time",
    "Synchronisation",
    "Angular rate input range",
    "Stimulation for ground testing",
    "Axes dependency",
]


def fog_view(measured: dict[str, MeasuredValue] | None = None) -> Any:
    return datasheet_view(load_spec(SPECS / "fog-geo-3axis.yaml"), measured)


def test_every_field_of_figure_b1_is_on_the_sheet() -> None:
    view = fog_view()
    assert [entry.label for entry in view.identity] == FIGURE_B1_IDENTITY
    items = {group.name: list(dict.fromkeys(r.item for r in group.rows)) for group in view.groups}
    assert items == FIGURE_B1_PERFORMANCE
    assert [entry.label for entry in view.features] == FIGURE_B1_FEATURES


def test_product_facts_print_as_written_in_the_spec() -> None:
    identity = {entry.label: entry.lines for entry in fog_view().identity}
    assert identity["Power"] == ("10 W",)
    assert identity["Voltage"] == ("28 V (range 22 V to 37 V)",)
    assert identity["Mass"] == ("4.9 kg",)
    assert identity["Dimensions"] == ("250 mm x 180 mm x 130 mm (w x d x h)",)
    assert identity["Operating temperature"] == ("-20 degC to 60 degC",)
    assert identity["Specification"] == ("GEO-AOCS-GYR-SPEC-0001 issue 2.1",)


def test_specified_values_come_from_the_requirements_in_the_users_units() -> None:
    rows = {row.requirement_id: row for group in fog_view().groups for row in group.rows}
    assert rows["GYR-NOISE-050"].specified == "≤ 0.003 deg/sqrt(h) (max)"
    assert rows["GYR-NOISE-030"].conditions == "at 50 Hz"
    assert rows["GYR-BIAS-080"].specified == "≤ 0.005 deg/h (peak-to-peak)"
    assert rows["GYR-BIAS-080"].conditions == "over 24 h; T 1000 s"
    assert rows["GYR-SF-040"].conditions == "input -10 deg/s to 10 deg/s"
    assert rows["GYR-MIS-090"].clause == "5.4.5.2.4a"
    # the warm-up bias (phase warm-up) is no EOL performance line
    assert "GYR-WARM-030" not in rows


def test_lower_bounds_print_with_their_sign() -> None:
    features = {entry.label: entry.lines for entry in fog_view().features}
    assert any("≥ 10 Hz" in line and "GYR-BW-010" in line for line in features["Bandwidth"])
    assert any("≥ 90 %" in line for line in features["Failure detection"])


def test_a_line_without_requirement_says_not_specified(tmp_path: Path) -> None:
    def drop_rrw(data: dict[str, Any]) -> None:
        data["requirements"] = [r for r in data["requirements"] if r["metric"] != "noise.rrw"]

    view = datasheet_view(load_spec(edited_spec(tmp_path, drop_rrw)))
    rrw = [row for group in view.groups for row in group.rows if row.item == "RRW"]
    assert [(row.specified, row.requirement_id) for row in rrw] == [(NOT_SPECIFIED, "")]


def test_a_spec_without_product_still_gives_a_sheet(tmp_path: Path) -> None:
    view = datasheet_view(load_spec(edited_spec(tmp_path, lambda data: data.pop("product"))))
    identity = {entry.label: entry.lines for entry in view.identity}
    assert identity["Power"] == (NOT_GIVEN,)
    # the spec's own sections stand in for the product's
    assert identity["Output frequency"] == ("50 Hz",)
    assert identity["Configuration"] == ("multiple-axis, 3 axes",)
    assert any("no product section" in note for note in view.notes)


def test_measured_values_stand_beside_the_specified_ones() -> None:
    arw = MeasuredValue("0.0021 deg/sqrt(h)", "C", "compliant")
    start_up = MeasuredValue("", "NV", "not verified")
    view = fog_view({"GYR-NOISE-050": arw, "GYR-START-010": start_up})
    rows = {row.requirement_id: row for group in view.groups for row in group.rows}
    assert view.has_measured
    assert rows["GYR-NOISE-050"].measured == arw
    assert rows["GYR-NOISE-070"].measured is None
    start = {entry.label: entry.lines for entry in view.features}["Start-up and warm-up time"]
    assert any(line.endswith("; measured: not verified") for line in start)
    html = render_html("datasheet.html.j2", view)
    assert '<th scope="col">Measured</th>' in html
    assert '0.0021 deg/sqrt(h) <span class="verdict verdict-C" title="compliant">C</span>' in html
    assert render_pdf("datasheet.typ", view).startswith(b"%PDF-")
    assert '<th scope="col">Measured</th>' not in render_html("datasheet.html.j2", fog_view())


def test_measured_values_for_unknown_requirements_are_refused() -> None:
    with pytest.raises(UsageError, match="NOPE-1"):
        fog_view({"NOPE-1": MeasuredValue("1 s", "C", "compliant")})


def test_the_photograph_is_embedded_in_html_and_pdf(tmp_path: Path) -> None:
    (tmp_path / "unit.png").write_bytes(tiny_png())
    path = edited_spec(tmp_path, lambda data: data["product"].update(photograph="unit.png"))
    view = datasheet_view(load_spec(path))
    assert view.photograph is not None and view.photograph.name == "photograph.png"
    html = render_html("datasheet.html.j2", view)
    assert 'src="data:image/png;base64,' in html
    assert '"photograph": {"media_type": "image/png", "name": "photograph.png"}' in view_json(view)
    assert render_pdf("datasheet.typ", view).startswith(b"%PDF-")


def test_a_missing_photograph_is_a_spec_error_at_its_line(tmp_path: Path) -> None:
    path = edited_spec(tmp_path, lambda data: data["product"].update(photograph="gone.png"))
    with pytest.raises(SpecError, match="does not exist") as caught:
        datasheet_view(load_spec(path))
    assert caught.value.where is not None and caught.value.where.line is not None
    line = path.read_text(encoding="utf-8").splitlines()[caught.value.where.line - 1]
    assert "gone.png" in line


def test_html_is_self_contained() -> None:
    html = render_html("datasheet.html.j2", fog_view())
    assert "<style>" in html and "<svg" in html
    for fetch in ("<link", "<script", 'src="http', "url(http", "@import"):
        assert fetch not in html


def test_the_same_spec_gives_the_same_pdf() -> None:
    assert render_pdf("datasheet.typ", fog_view()) == render_pdf("datasheet.typ", fog_view())
