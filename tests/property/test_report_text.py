"""Any text a spec may hold renders as that text: escaped in HTML, typeset as-is in PDF."""

from __future__ import annotations

import dataclasses
import html
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ecssgyro.io.html import render_html
from ecssgyro.io.pdf import render_pdf
from ecssgyro.report.datasheet import DatasheetView, datasheet_view
from ecssgyro.spec.loader import load_spec
from tests.conftest import SPECS

VIEW = datasheet_view(load_spec(SPECS / "mems-leo-smallsat.yaml"))
#: Characters that mean something in HTML or Typst markup, with letters between them.
MARKUP = st.text(alphabet="#$*_<>&\"'[]{}()\\/@=`~-+.:;ab ", min_size=1, max_size=30)
ANY_TEXT = st.text(
    alphabet=st.characters(blacklist_categories=("Cs", "Cc")), min_size=1, max_size=40
)


def with_name(name: str) -> DatasheetView:
    return dataclasses.replace(VIEW, name=name, supplier=name)


@settings(max_examples=60, deadline=None)
@given(ANY_TEXT)
def test_html_holds_any_text_escaped(text: str) -> None:
    rendered = render_html("datasheet.html.j2", with_name(text))
    escaped = html.escape(text, quote=True).replace("&quot;", "&#34;").replace("&#x27;", "&#39;")
    assert f"<h1>{escaped}</h1>" in rendered


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(ANY_TEXT)
def test_pdf_typesets_any_text(text: str) -> None:
    assert render_pdf("datasheet.typ", with_name(text)).startswith(b"%PDF-")


@pytest.mark.skipif(shutil.which("pdftotext") is None, reason="apt-get install poppler-utils")
@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(MARKUP.filter(lambda t: t.strip()))
def test_pdf_prints_markup_characters_as_written(text: str) -> None:
    with tempfile.TemporaryDirectory() as folder:
        pdf = Path(folder) / "sheet.pdf"
        # guards at both ends: pdftotext joins a line that ends with '-' to the next
        pdf.write_bytes(render_pdf("datasheet.typ", with_name(f"«{text}»")))
        out = subprocess.run(
            ["pdftotext", "-l", "1", str(pdf), "-"], capture_output=True, check=True, timeout=60
        ).stdout.decode("utf-8")
    assert f"«{''.join(text.split())}»" in "".join(out.split())
