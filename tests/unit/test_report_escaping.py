"""Text from a spec is data, never markup: HTML and Typst code in a spec print as text."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from ecssgyro.io.html import render_html
from ecssgyro.io.pdf import render_pdf
from ecssgyro.report.datasheet import datasheet_view
from ecssgyro.spec.loader import load_spec
from tests.unit.report_helpers import edited_spec, pdf_text

SCRIPT = "<script>alert(1)</script>"
TYPST_READ = '#read("/etc/passwd")'
TYPST_MARKUP = "*bold* _emph_ $x^2$ @ref <lbl> ] \\ //"


def hostile(data: dict[str, Any]) -> None:
    data["document"]["title"] = f"Title {SCRIPT}"
    data["product"]["name"] = f"Gyro {SCRIPT} {TYPST_READ}"
    data["product"]["flight_experience"] = TYPST_MARKUP
    data["product"]["supplier"] = '#eval("1 + 1") & <b>x</b>'
    arw = next(r for r in data["requirements"] if r["metric"] == "noise.arw")
    arw["title"] = f"arw {TYPST_READ} <i>{SCRIPT}</i>"


@pytest.fixture
def hostile_view(tmp_path: Path) -> Any:
    return datasheet_view(load_spec(edited_spec(tmp_path, hostile)))


def test_html_escapes_markup_from_the_spec(hostile_view: Any) -> None:
    html = render_html("datasheet.html.j2", hostile_view)
    assert SCRIPT not in html and "<b>x</b>" not in html
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert "arw #read(&#34;/etc/passwd&#34;) &lt;i&gt;" in html
    assert "&lt;b&gt;x&lt;/b&gt;" in html
    assert "<script" not in html


def test_pdf_prints_typst_code_from_the_spec_as_text(hostile_view: Any, tmp_path: Path) -> None:
    pdf = tmp_path / "hostile.pdf"
    pdf.write_bytes(render_pdf("datasheet.typ", hostile_view))
    text = pdf_text(pdf)
    if text is None:
        pytest.skip("pdftotext missing: apt-get install poppler-utils")
    flat = " ".join(text.split())
    assert TYPST_READ in flat
    assert SCRIPT in flat
    assert '#eval("1 + 1")' in flat
    cells = " ".join((pdf_text(pdf, layout=False) or "").split())
    assert f"arw {TYPST_READ} <i>{SCRIPT}</i>" in cells
    assert " ".join(TYPST_MARKUP.split()) in flat
    assert "root:" not in text
