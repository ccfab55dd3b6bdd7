"""The Annex A FMM description: every DRD section, the model's parameters, expected outputs
that agree with the closed form of the noise terms, and model text printed as text."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from ecssgyro.cli.app import main
from ecssgyro.io.html import render_html
from ecssgyro.io.pdf import render_pdf
from ecssgyro.report.fmm_doc import FmmDocView, fmm_doc_view
from ecssgyro.sim.expected import adev_closed_form as adev_model
from ecssgyro.sim.expected import static_profile
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.run import load_gyro_model
from ecssgyro.standard import glossary
from tests.conftest import SPECS
from tests.unit.report_helpers import pdf_text

MODEL = SPECS / "fmm" / "astrix120-fog.yaml"
SCRIPT = "<script>alert(1)</script>"
TYPST_READ = '#read("/etc/passwd")'


@pytest.fixture(scope="module")
def view() -> FmmDocView:
    return fmm_doc_view(load_gyro_model(MODEL), MODEL, profile=static_profile(900.0))


def test_every_parameter_of_the_model_file_is_listed(view: FmmDocView) -> None:
    data = yaml.safe_load(MODEL.read_text(encoding="utf-8"))
    listed = {row.name: row for group in view.parameters for row in group.rows}
    for section, values in data.items():
        if isinstance(values, dict):
            for name in values:
                assert f"{section}.{name}" in listed, f"{section}.{name}"
    arw = listed["noise.arw"]
    assert (arw.nominal, arw.worst_case) == ("0.002 deg/sqrt(h)", "0.003 deg/sqrt(h)")
    assert listed["bias.value"].spread == "0.1 deg/h (normal)"
    assert listed["compensation.enabled"].nominal == "yes"


def test_chain_covers_every_item_of_5_5f(view: FmmDocView) -> None:
    clauses = " ".join(step.clause for step in view.chain)
    for item in range(1, 15):
        assert f"5.5f.{item}" in clauses, item


def test_definitions_are_the_glossary(view: FmmDocView) -> None:
    assert len(view.terms) == len(glossary().terms)
    assert len(view.abbreviations) == len(glossary().abbreviations)


def test_expected_adev_agrees_with_the_closed_form(view: FmmDocView) -> None:
    """A simulated nominal unit against IEEE 952's sum of the nominal terms (not our own fit)."""
    model_row = view.expected.rows[-1]
    assert model_row[0] == "model"
    for row in view.expected.rows[:-1]:
        for simulated, closed in zip(row[1:3], model_row[1:3], strict=True):
            assert float(simulated) == pytest.approx(float(closed), rel=0.15)
    assert len(view.figures) == 1 and view.figures[0].svg.startswith("<svg")


def test_closed_form_of_white_rate_noise() -> None:
    """ARW alone: sigma(tau) = N / sqrt(tau); at 1 h, 0.002 deg/sqrt(h) reads 0.002 deg/h."""
    data = yaml.safe_load(MODEL.read_text(encoding="utf-8"))
    data["noise"] = {"arw": "0.002 deg/sqrt(h)"}
    data["output"].pop("angle_lsb")
    model = GyroModel.model_validate(data)
    (value,) = adev_model(model, np.array([3600.0]))
    assert value == pytest.approx(0.002 * math.pi / 180 / 3600, rel=1e-9)


def test_abbreviations_print_once_each(view: FmmDocView) -> None:
    html = render_html("fmm.html.j2", view)
    table = html[html.index("<h3>Abbreviations</h3>") : html.index("<h3>Variables")]
    assert '<th scope="col"></th>' not in table, "no empty column heading"
    first = view.abbreviations[0]
    assert f"<tr><td>{first.key}</td><td>{first.definition}</td></tr>" in table


def test_prose_has_no_doubled_words_or_stale_limits(view: FmmDocView) -> None:
    prose = " ".join((*view.assumptions, *view.limitations, *view.constraints))
    words = prose.lower().replace("-", " ").split()
    doubled = [a for a, b in itertools.pairwise(words) if a == b]
    assert doubled == [], doubled
    assert "chunk" in prose, "records are made in chunks (ecssgyro.sim.engine)"
    assert "one pass in memory" not in prose


def test_long_parameter_names_may_break_in_the_pdf(view: FmmDocView, tmp_path: Path) -> None:
    """A dotted name wider than its column breaks at a dot or an underscore instead of
    running over the nominal value."""
    pdf = tmp_path / "fmm.pdf"
    pdf.write_bytes(render_pdf("fmm.typ", view))
    text = pdf_text(pdf)
    if text is None:
        pytest.skip("pdftotext missing: apt-get install poppler-utils")
    longest = max((row.name for group in view.parameters for row in group.rows), key=len)
    assert len(longest) > 40
    lines = [line for line in text.splitlines() if longest.split(".")[0] + "." in line]
    assert all(len(line.split()[0]) <= 40 for line in lines)


def test_html_sections_and_hostile_model_text(tmp_path: Path) -> None:
    data = yaml.safe_load(MODEL.read_text(encoding="utf-8"))
    data["name"] = f"Gyro {SCRIPT} {TYPST_READ}"
    data["description"] = f"*bold* {SCRIPT}"
    hostile = tmp_path / "hostile.yaml"
    hostile.write_text(yaml.safe_dump(data), encoding="utf-8")
    view = fmm_doc_view(load_gyro_model(hostile), hostile, profile=static_profile(300.0))
    html = render_html("fmm.html.j2", view)
    for number in range(1, 7):
        assert f'id="s{number}"' in html
    assert SCRIPT not in html and "<script" not in html
    assert "&lt;script&gt;" in html
    pdf = tmp_path / "fmm.pdf"
    pdf.write_bytes(render_pdf("fmm.typ", view))
    text = pdf_text(pdf)
    if text is None:
        pytest.skip("pdftotext missing: apt-get install poppler-utils")
    flat = " ".join(text.split())
    assert view.header.document_id in flat
    assert SCRIPT in flat and TYPST_READ in flat and "root:" not in text
    for heading in (
        "1 Introduction",
        "2 Applicable",
        "3 Definitions",
        "4 Functional",
        "5 Software tools",
        "6 Files",
    ):
        assert heading in flat, heading


def test_fmm_doc_command(tmp_path: Path) -> None:
    profile = tmp_path / "static.yaml"
    profile.write_text(
        "name: short\nrole: static\nsite: {latitude: 45 deg}\n"
        "segments:\n  - {kind: static, duration: 300 s}\n",
        encoding="utf-8",
    )
    output = tmp_path / "fmm.html"
    code = main(
        [
            "fmm-doc",
            str(MODEL),
            "-p",
            str(profile),
            "-o",
            str(output),
            "--document-id",
            "FMM-TEST-1",
            "--issue",
            "2",
        ]
    )
    assert code == 0
    html = output.read_text(encoding="utf-8")
    assert "FMM-TEST-1" in html and "static.yaml" in html
    assert main(["fmm-doc", str(MODEL), "-o", str(tmp_path / "x.docx")]) == 2
