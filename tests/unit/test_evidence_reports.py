"""Every report says what the evidence under its values is (5.1.2): simulated or measured,
BOL or EOL, and an ensemble shortfall, in a banner and on each value."""

from __future__ import annotations

import csv
import html as html_module
import io
import re
from pathlib import Path

import openpyxl
import pytest

from ecssgyro.cli.verify import summary_table
from ecssgyro.io.formats import COMPLIANCE
from ecssgyro.io.html import render_html
from ecssgyro.io.pdf import render_pdf
from ecssgyro.report.datasheet import datasheet_view
from ecssgyro.report.evidence import banners
from ecssgyro.report.matrix import MatrixView, matrix_view
from ecssgyro.report.measured import measured_value
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.results import EnsembleStatus, Measured, Results, VerdictCap
from tests.conftest import SPECS
from tests.unit.matrix_helpers import make_results
from tests.unit.report_helpers import edited_spec, pdf_text

SIMULATED_EOL = "simulated, EOL = BOL + allowances"
SIMULATED_BOL = "simulated, BOL"


def evidence_results(*, simulated: bool = True, agreed: int = 4) -> Results:
    """The hand-made results with a two-unit campaign against an ensemble of `agreed`: R-ARW
    held at PC by the shortfall, R-NV an EOL requirement without allowance (BOL value)."""
    results = make_results()
    units = ["SN-1", "SN-2"]
    kind = "simulated" if simulated else "measured"
    changed = []
    for result in results.requirements:
        if result.id == "R-ARW":
            result = result.model_copy(
                update={
                    "verdict": "partially-compliant",
                    "uncapped_verdict": "compliant",
                    "caps": [VerdictCap(cause="ensemble", reason="4 agreed, 2 gave values")],
                    "life": "EOL",
                    "eol_allowance": Measured(si=1e-8, text="0.0001 deg/sqrt(h)"),
                    "evidence_kind": kind,
                    "ensemble_units": 2,
                }
            )
        elif result.id == "R-NV":
            result = result.model_copy(
                update={
                    "measured": Measured(si=2e-8, text="0.004 deg/h"),
                    "uncapped_verdict": "compliant",
                    "caps": [VerdictCap(cause="eol-allowance", reason="no allowance")],
                    "life": "BOL",
                    "evidence_kind": kind,
                    "ensemble_units": 2,
                }
            )
        changed.append(result)
    ensemble = EnsembleStatus(
        agreed_sensors=agreed,
        description="the flight lot",
        units=units,
        simulated_units=units if simulated else [],
    )
    return results.model_copy(update={"requirements": changed, "ensemble": ensemble})


def test_banners_name_the_simulated_units_the_shortfall_and_the_missing_allowance() -> None:
    found = banners(evidence_results())
    assert len(found) == 3
    simulated, shortfall, eol = found
    assert simulated.startswith("SIMULATED EVIDENCE") and "SN-1, SN-2" in simulated
    assert "ensemble of 4 sensors" in shortfall and "the campaign has 2" in shortfall
    assert "1 requirement that the values alone make compliant is held at partially" in shortfall
    assert eol.startswith("EOL NOT SHOWN: 1 requirement at EOL conditions is not verified")


def test_measured_hardware_with_a_full_ensemble_needs_no_warning_but_the_eol_one() -> None:
    found = banners(evidence_results(simulated=False, agreed=2))
    assert len(found) == 2 and found[1].startswith("EOL NOT SHOWN")
    assert found[0].startswith("ENSEMBLE: some verdicts rest on fewer units than the 2 agreed")
    assert "1 requirement that the values alone make compliant is held" in found[0]
    hardware = EnsembleStatus(agreed_sensors=2, units=["SN-1", "SN-2"])
    assert banners(make_results().model_copy(update={"ensemble": hardware})) == ()
    (older,) = banners(make_results())
    assert older.startswith("EVIDENCE NOT RECORDED")
    ensemble = {e.label: e.lines for e in matrix_view(make_results()).sources}["Ensemble"]
    assert ensemble == ("not recorded in these results",)


def test_each_matrix_value_says_what_it_is() -> None:
    view = matrix_view(evidence_results())
    rows = {row.id: row for row in view.requirements}
    assert rows["R-ARW"].basis == SIMULATED_EOL and rows["R-ARW"].simulated
    assert rows["R-NV"].basis == SIMULATED_BOL
    assert rows["R-ARW"].measured_with_basis.endswith(f"(worst unit SN-1); {SIMULATED_EOL}")
    assert rows["R-PC"].basis == "" and rows["R-PC"].measured_with_basis == "-"
    assert "EOL = BOL + allowances value" in rows["R-ARW"].statistics
    assert "2 units" in rows["R-ARW"].statistics
    ensemble = {entry.label: entry.lines for entry in view.sources}["Ensemble"]
    assert ensemble == (
        "agreed: 4 sensors (the flight lot)",
        "in the campaign: 2 units (SN-1, SN-2), simulated",
    )
    assert view.value_heading == "Simulated (FMM)"
    measured = matrix_view(evidence_results(simulated=False))
    assert {row.id: row for row in measured.requirements}["R-NV"].basis == "measured, BOL"
    assert measured.value_heading == "Measured"


def render(view: MatrixView, name: str) -> bytes:
    """The compliance report of a view in the format `name`, as the command writes it."""
    return COMPLIANCE.by_name[name].render(view)


def _visible_text(page: str) -> str:
    return " ".join(html_module.unescape(re.sub(r"<[^>]+>", " ", page)).split())


def test_html_matrix_shows_the_banners_and_marks_each_value() -> None:
    page = render(matrix_view(evidence_results()), "html").decode("utf-8")
    assert page.count('<p class="banner" role="note">') == 3
    assert '<th scope="col">Simulated (FMM)</th>' in page
    assert '<th scope="col">Measured</th>' not in page
    text = _visible_text(page)
    assert "SIMULATED EVIDENCE: every test value comes from units drawn by the FMM" in text
    assert f"0.002 deg/sqrt(h) (worst unit SN-1) {SIMULATED_EOL}" in text
    assert f'<span class="basis simulated">{SIMULATED_BOL}</span>' in page


def test_pdf_matrix_shows_the_banners_and_marks_each_value(tmp_path: Path) -> None:
    pdf = tmp_path / "matrix.pdf"
    pdf.write_bytes(render(matrix_view(evidence_results()), "pdf"))
    text = pdf_text(pdf, layout=False)
    if text is None:
        pytest.skip("pdftotext missing: apt-get install poppler-utils")
    flat = " ".join(text.split())
    assert "SIMULATED EVIDENCE" in flat and "ENSEMBLE SHORTFALL" in flat
    assert "EOL NOT SHOWN" in flat
    assert SIMULATED_BOL in flat and "EOL = BOL +" in flat


def test_spreadsheets_and_markdown_mark_each_value(tmp_path: Path) -> None:
    view = matrix_view(evidence_results())
    rows = list(csv.reader(io.StringIO(render(view, "csv").decode("utf-8"))))
    measured = rows[0].index("Simulated (FMM) [Unit]")
    basis = rows[0].index("Simulated (FMM): what it is")
    unit = rows[0].index("Unit")
    assert not [name for name in rows[0] if name.startswith("Measured")]
    by_id = {row[0]: row for row in rows[1:]}
    assert by_id["R-ARW"][basis].endswith(SIMULATED_EOL)
    nv = by_id["R-NV"]
    assert (nv[measured], nv[unit], nv[basis]) == ("0.004", "deg/h", SIMULATED_BOL)
    path = tmp_path / "m.xlsx"
    path.write_bytes(render(view, "xlsx"))
    book = openpyxl.load_workbook(path)
    sources = {row[0].value: row[1].value for row in book["Sources"].iter_rows(min_row=2)}
    assert sources["Ensemble"].startswith("agreed: 4 sensors")
    warnings = [r[1].value for r in book["Sources"].iter_rows(min_row=2) if r[0].value == "Warning"]
    assert len(warnings) == 3 and warnings[0].startswith("SIMULATED EVIDENCE")
    cells = [str(c.value) for row in book["Matrix"].iter_rows(min_row=2) for c in row]
    assert any(cell.endswith(SIMULATED_EOL) for cell in cells)
    markdown = render(view, "md").decode("utf-8")
    assert "> **SIMULATED EVIDENCE" in markdown and "> **ENSEMBLE SHORTFALL" in markdown
    assert SIMULATED_BOL in markdown


def test_the_verify_table_says_what_each_value_is() -> None:
    table = summary_table(evidence_results())
    lines = table.splitlines()
    assert lines[0].split() == ["requirement", "verdict", "value", "value", "is", "limit", "margin"]
    arw = next(line for line in lines if line.startswith("R-ARW"))
    assert " PC " in arw and SIMULATED_EOL in arw
    assert any(line.startswith("SIMULATED EVIDENCE") for line in lines)
    assert any(line.startswith("ENSEMBLE SHORTFALL") for line in lines)
    assert lines[-1].startswith(f"{len(evidence_results().requirements)} requirements:")


# --- the data sheet ------------------------------------------------------------------------


def geo_results() -> Results:
    """The hand-made evidence results renamed to two requirements of the GEO spec."""
    results = evidence_results()
    names = {"R-ARW": "GYR-NOISE-050", "R-NV": "GYR-BIAS-080"}
    kept = [r.model_copy(update={"id": names[r.id]}) for r in results.requirements if r.id in names]
    return results.model_copy(update={"requirements": kept})


def test_data_sheet_values_say_simulated_and_their_life() -> None:
    results = geo_results()
    measured = {r.id: measured_value(r) for r in results.requirements}
    assert measured["GYR-NOISE-050"].basis == SIMULATED_EOL
    assert measured["GYR-NOISE-050"].line == f"0.002 deg/sqrt(h), {SIMULATED_EOL} (PC)"
    view = datasheet_view(
        load_spec(SPECS / "fog-geo-3axis.yaml"), measured, banners=banners(results)
    )
    assert view.measured_heading == "Simulated (FMM)"
    assert view.performance_title == "EOL performance"
    rows = {row.requirement_id: row for group in view.groups for row in group.rows}
    assert rows["GYR-NOISE-050"].life == "EOL"
    page = render_html("datasheet.html.j2", view)
    text = _visible_text(page)
    assert '<th scope="col">Measured</th>' not in page
    assert '<th scope="col">Simulated (FMM)</th>' in page
    assert page.count('<p class="banner" role="note">') == 3
    assert f"0.004 deg/h NV {SIMULATED_BOL}" in text
    assert "≤ 0.003 deg/sqrt(h) (max) EOL" in text


def test_data_sheet_pdf_shows_the_banner_and_the_marks(tmp_path: Path) -> None:
    results = geo_results()
    measured = {r.id: measured_value(r) for r in results.requirements}
    view = datasheet_view(
        load_spec(SPECS / "fog-geo-3axis.yaml"), measured, banners=banners(results)
    )
    pdf = tmp_path / "sheet.pdf"
    pdf.write_bytes(render_pdf("datasheet.typ", view))
    text = pdf_text(pdf, layout=False)
    if text is None:
        pytest.skip("pdftotext missing: apt-get install poppler-utils")
    flat = " ".join(text.split())
    assert "SIMULATED EVIDENCE" in flat and "Simulated (FMM)" in flat
    assert SIMULATED_BOL in flat and "EOL performance" in flat


def test_a_bol_requirement_is_labelled_bol_and_the_title_no_longer_says_eol(
    tmp_path: Path,
) -> None:
    def bol_noise(data: dict[str, object]) -> None:
        conditions = data["conditions"]
        assert isinstance(conditions, dict)
        conditions["bol-lab"] = {"life": "BOL", "description": "laboratory, BOL"}
        requirements = data["requirements"]
        assert isinstance(requirements, list)
        for requirement in requirements:
            if requirement["id"] == "GYR-NOISE-050":
                requirement["conditions"] = "bol-lab"

    view = datasheet_view(load_spec(edited_spec(tmp_path, bol_noise)))
    rows = {row.requirement_id: row for group in view.groups for row in group.rows}
    assert rows["GYR-NOISE-050"].life == "BOL"
    assert rows["GYR-BIAS-080"].life == "EOL"
    assert view.performance_title == "Performance (EOL and BOL lines marked)"
