"""What a reader of the reports sees: numbers without e-notation or doubled units, limits that
read the right way round, verdicts in words, badges with enough contrast, links that land,
and spreadsheets that print with their identification."""

from __future__ import annotations

import re
from pathlib import Path

import openpyxl
import pytest

from ecssgyro.core.resources import resource_dir
from ecssgyro.io.formats import COMPLIANCE
from ecssgyro.report.datasheet import MEASURED_NOTE, datasheet_view
from ecssgyro.report.matrix import MatrixView, matrix_view
from ecssgyro.report.plots import common_decimals, thermal_figure
from ecssgyro.report.texts import (
    performance_label,
    plain_number,
    value_with_uncertainty,
    verdict_words,
)
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.plot_data import PlateauBias, ThermalPlot, ThermalSeries
from ecssgyro.verify.results import VERDICT_ABBREVIATIONS, Measured
from tests.conftest import SPECS
from tests.unit.matrix_helpers import make_results
from tests.unit.report_helpers import pdf_text

E_NOTATION = re.compile(r"\d[eE][-+]?\d")


@pytest.fixture(scope="module")
def view() -> MatrixView:
    return matrix_view(make_results())


# --- numbers -------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("value", "uncertainty", "expected"),
    [
        ("0.002022 deg/sqrt(h)", "1.521e-05 deg/sqrt(h)", "0.002022 ± 0.000015 deg/sqrt(h)"),
        ("0.02121 deg/h", "0.01632 deg/h", "0.02121 ± 0.016 deg/h"),
        ("6.025 ppm", "1.47e-05 ppm", "6.025 ± 0.000015 ppm"),
        ("5.1 s", "0.1 s", "5.1 ± 0.1 s"),
        ("0.612 x template", "0.11 x template", "0.612 ± 0.11 x template"),
        ("24.5 x template", "0 x template", "24.5 x template"),
        ("5.1 s", None, "5.1 s"),
        ("3 arcsec", "1e-05 deg", "3 arcsec ± 0.00001 deg"),
        # a value written out keeps its uncertainty written out, however small (28 h ARW)
        ("0.001383 deg/sqrt(h)", "9.8e-07 deg/sqrt(h)", "0.001383 ± 0.00000098 deg/sqrt(h)"),
        ("3e-09 rad", "1.2e-10 rad", "3e-09 ± 1.2e-10 rad"),
    ],
)
def test_value_with_uncertainty(value: str, uncertainty: str | None, expected: str) -> None:
    assert value_with_uncertainty(value, uncertainty) == expected


def test_plain_number_writes_out_e_notation_only() -> None:
    assert plain_number("6.02e-06 x allowed error") == "0.00000602 x allowed error"
    assert plain_number("unit A120-002 at 1e-09 rad") == "unit A120-002 at 1e-09 rad"
    assert plain_number("12.5e3 ppm") == "12500 ppm"
    assert plain_number("0.0 deg/h") == "0.0 deg/h"


def test_performance_of_a_lower_limit_reads_min() -> None:
    assert performance_label("max", "lower") == "min"
    assert performance_label("max", "upper") == "max"
    assert performance_label("95%", "lower") == "95%"


def test_verdict_words() -> None:
    assert verdict_words("not-verified") == "not verified"
    assert verdict_words("to-be-specified") == "to be specified"
    assert verdict_words("non-compliant") == "non-compliant"
    assert verdict_words("no-requirement") == "no requirement"


def test_datasheet_with_results_explains_its_badges() -> None:
    from ecssgyro.report.views import MeasuredValue

    loaded = load_spec(SPECS / "fog-geo-3axis.yaml")
    assert MEASURED_NOTE not in datasheet_view(loaded).notes
    measured = {"GYR-NOISE-050": MeasuredValue("0.002 deg/sqrt(h)", "C", "compliant")}
    notes = datasheet_view(loaded, measured).notes
    assert MEASURED_NOTE in notes
    for words in ("C compliant", "NC non-compliant", "NV not verified", "± its standard"):
        assert words in MEASURED_NOTE


def test_plots_have_a_text_alternative(view: MatrixView) -> None:
    html = COMPLIANCE.by_name["html"].render(view).decode("utf-8")
    for figure in view.figures:
        assert f'<div role="img" aria-label="{figure.title}"><svg' in html


def test_datasheet_lower_limits_read_min() -> None:
    view = datasheet_view(load_spec(SPECS / "fog-geo-3axis.yaml"))
    features = {entry.label: entry.lines for entry in view.features}
    bandwidth = " ".join(features["Bandwidth"])
    assert "≥ 10 Hz (min)" in bandwidth, bandwidth
    assert "≥ 90 % (min)" in " ".join(features["Failure detection"])
    assert view.eol_life.startswith("EOL at the end of a 15.5 year life")


def test_matrix_cells_have_no_e_notation() -> None:
    results = make_results()
    first = results.requirements[0]
    results.requirements[0] = first.model_copy(
        update={
            "measured": Measured(
                si=5.8e-7, text="0.002022 deg/sqrt(h)", uncertainty_text="1.521e-05 deg/sqrt(h)"
            ),
            "margin": Measured(si=1e-12, text="6.02e-06 deg/sqrt(h)"),
        }
    )
    row = matrix_view(results).requirements[0]
    assert row.measured == "0.002022 ± 0.000015 deg/sqrt(h) (worst unit SN-1)"
    assert not E_NOTATION.search(row.margin), row.margin


def test_thermal_legend_prints_slopes_alike() -> None:
    def series(axis: str, slope: float) -> ThermalSeries:
        plateaus = [
            PlateauBias(bias=0.0, uncertainty=1e-9, temperature=298.15, start=0.0, end=1.0),
            PlateauBias(
                bias=slope * 30.0, uncertainty=1e-9, temperature=328.15, start=2.0, end=3.0
            ),
        ]
        return ThermalSeries(unit="SN-1", axis=axis, slope=slope, plateaus=plateaus)

    per_deg_h = 1.0 / 206264.80624709636  # 1 deg/h in rad/s
    plot = ThermalPlot(series=[series("X", 2.37e-4 * per_deg_h), series("Y", -2.33e-6 * per_deg_h)])
    legend = thermal_figure(plot).axes[0].get_legend()
    labels = [text.get_text() for text in legend.get_texts()]
    assert labels == ["SN-1 X: +0.000237 deg/h/degC", "SN-1 Y: -0.000002 deg/h/degC"]
    assert common_decimals([0.0]) == 0
    assert common_decimals([12.3, 1.0]) == 1


# --- colours -------------------------------------------------------------------------------------


def _luminance(hex_colour: str) -> float:
    channels = [int(hex_colour[i : i + 2], 16) / 255 for i in (1, 3, 5)]
    linear = [c / 12.92 if c <= 0.03928 else ((c + 0.055) / 1.055) ** 2.4 for c in channels]
    return 0.2126 * linear[0] + 0.7152 * linear[1] + 0.0722 * linear[2]


def _contrast_with_white(hex_colour: str) -> float:
    return 1.05 / (_luminance(hex_colour) + 0.05)


def test_verdict_badges_are_legible_and_alike_in_html_and_pdf() -> None:
    templates = resource_dir("templates")
    css = (templates / "report.css").read_text(encoding="utf-8")
    typst = (templates / "report.typ").read_text(encoding="utf-8")
    html_colours = dict(re.findall(r"\.verdict-(\w+) \{ background: (#[0-9a-f]{6}); \}", css))
    pdf_colours = dict(re.findall(r"(\w+): rgb\(\"(#[0-9a-f]{6})\"\)", typst))
    assert set(html_colours) == set(VERDICT_ABBREVIATIONS.values())  # CW among them
    assert html_colours == pdf_colours
    for verdict, colour in html_colours.items():
        # white bold 11.5 px letters on the badge: WCAG AA asks 4.5:1 for text that small
        assert _contrast_with_white(colour) >= 4.5, (verdict, colour)
    matrix_css = (templates / "matrix.css").read_text(encoding="utf-8")
    none = re.search(r"\.verdict-none \{[^}]*color: (#[0-9a-f]{6})", matrix_css)
    assert none is not None and _contrast_with_white(none.group(1)) >= 4.5


# --- HTML navigation -----------------------------------------------------------------------------


def test_every_link_of_the_matrix_lands(view: MatrixView) -> None:
    html = COMPLIANCE.by_name["html"].render(view).decode("utf-8")
    ids = set(re.findall(r'\sid="([^"]+)"', html))
    targets = re.findall(r'href="#([^"]+)"', html)
    assert targets
    assert sorted({t for t in targets if t not in ids}) == []


def test_open_items_link_to_the_matrix_row_and_plots_back(view: MatrixView) -> None:
    html = COMPLIANCE.by_name["html"].render(view).decode("utf-8")
    opened = html[html.index('id="open"') : html.index('id="matrix"')]
    assert 'href="#m-R-NL"' in opened, "an open item leads to its values and justification"
    assert 'href="#clause-5.4.4.2.2b"' in opened
    assert 'href="#req-R-ORPHAN"' in opened, "a requirement with no clause leads to its VCD row"
    assert 'href="#plot-2-R-NL"' in html, "the matrix row leads to its plot"
    assert '<figure class="plot" id="plot-2-R-NL">' in html


def test_the_matrix_has_an_index_of_its_clause_groups(view: MatrixView) -> None:
    html = COMPLIANCE.by_name["html"].render(view).decode("utf-8")
    index = html[html.index('<nav class="groups"') : html.index("</nav>", html.index('"groups"'))]
    for group in view.groups:
        assert f'href="#group-{group.key}"' in index, group.key
        assert f'id="group-{group.key}"' in html


def test_wide_tables_scroll_instead_of_overlapping(view: MatrixView) -> None:
    html = COMPLIANCE.by_name["html"].render(view).decode("utf-8")
    tables = html.count('<table class="matrix"')
    assert tables >= 5
    assert html.count('<div class="wide">\n  <table class="matrix"') == tables


def test_summary_speaks_verdicts_in_words(view: MatrixView) -> None:
    html = COMPLIANCE.by_name["html"].render(view).decode("utf-8")
    summary = html[html.index('id="summary"') : html.index('id="open"')]
    assert "not verified" in summary and "not-verified" not in summary.replace('"', " ")


# --- XLSX ----------------------------------------------------------------------------------------


def test_xlsx_prints_with_identification_and_formats(view: MatrixView, tmp_path: Path) -> None:
    path = tmp_path / "matrix.xlsx"
    path.write_bytes(COMPLIANCE.by_name["xlsx"].render(view))
    book = openpyxl.load_workbook(path)
    assert book.sheetnames[-1] == "Sources"
    sources = {row[0]: row[1] for row in book["Sources"].iter_rows(min_row=2, values_only=True)}
    assert sources["Specification"].startswith(f"{view.header.document_id} issue")
    assert sources["Report written by"] == view.header.generator
    requirements = book["Requirements"]
    margin = next(c.column for c in requirements[1] if c.value == "Margin [%]")
    value = requirements.cell(row=2, column=margin)
    assert value.value == 33.0 and value.number_format == "+0.0;-0.0;0.0"
    for sheet in book.worksheets:
        assert sheet.print_title_rows == "$1:$1", sheet.title
        assert sheet.page_setup.orientation == "landscape"
        assert view.header.document_id in (sheet.oddHeader.left.text or ""), sheet.title
        assert sheet.oddFooter.right.text == "Page &P of &N"
    summary = [row[1] for row in book["Summary"].iter_rows(min_row=2, values_only=True)]
    assert "not verified" in summary and "not-verified" not in summary


# --- PDF -----------------------------------------------------------------------------------------


def _pages(pdf: bytes, tmp_path: Path) -> list[list[str]]:
    path = tmp_path / "report.pdf"
    path.write_bytes(pdf)
    text = pdf_text(path)
    if text is None:
        pytest.skip("pdftotext missing: apt-get install poppler-utils")
    return [
        [line.strip() for line in page.splitlines() if line.strip()] for page in text.split("\f")
    ]


def test_matrix_pdf_never_leaves_a_group_heading_alone(view: MatrixView, tmp_path: Path) -> None:
    """A clause group's heading row stays with its first clause, and repeats on the next page
    when the group runs on."""
    headings = {f"{group.key} {group.heading}" for group in view.groups}
    pages = _pages(COMPLIANCE.by_name["pdf"].render(view), tmp_path)
    shown = 0
    for number, lines in enumerate(pages, start=1):
        body = [line for line in lines if not line.startswith(view.header.generator)]
        if body:
            assert body[-1] not in headings, f"page {number} ends with the heading {body[-1]}"
        shown += sum(1 for line in body if line in headings)
    assert shown > len(headings), "a group that runs onto the next page repeats its heading"


def test_pdf_pages_carry_the_document_date_and_title(tmp_path: Path) -> None:
    from ecssgyro.io.pdf import render_pdf

    sheet = datasheet_view(load_spec(SPECS / "fog-geo-3axis.yaml"))
    pages = _pages(render_pdf("datasheet.typ", sheet), tmp_path)
    for lines in pages:
        if not lines:
            continue
        assert lines[0].startswith(f"{sheet.header.document_id} issue {sheet.header.issue}")
        assert sheet.header.date in lines[0]
        assert any(sheet.header.title in line and "Page" in line for line in lines[-2:])
