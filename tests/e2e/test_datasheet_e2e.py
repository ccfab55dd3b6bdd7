"""The data sheets as a person sees them: HTML in headless Chromium, PDF pages through poppler.

These tests need the Debian packages `chromium` and `poppler-utils`; without them they skip
and say what to install.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from ecssgyro.cli.app import main
from tests.conftest import SPECS
from tests.e2e.narrow import overflow

EXAMPLES = {
    "fog-geo-3axis.yaml": ("Astrix 120-class three-axis FOG", "GEO-AOCS-GYR-SPEC-0001", "2.1"),
    "mems-leo-smallsat.yaml": (
        "STIM300-class MEMS rate sensor unit",
        "LEO-SS-AOCS-GYR-0007",
        "1.0",
    ),
}
#: The accent colour of the HTML table heads (templates/report.css, --accent: #1f4e79).
ACCENT = (0x1F, 0x4E, 0x79)


def need(tool: str, package: str) -> str:
    path = shutil.which(tool)
    if path is None:
        pytest.skip(f"{tool} missing: apt-get install {package}")
    return path


def run(*command: str) -> str:
    done = subprocess.run(command, capture_output=True, check=True, timeout=180)
    return done.stdout.decode("utf-8", errors="replace")


def ink_fraction(png: Path) -> float:
    """Share of pixels that are not (near) white: 0 for a blank page."""
    image = Image.open(png).convert("L")
    histogram = image.histogram()
    return 1.0 - sum(histogram[245:]) / (image.width * image.height)


def sheet(tmp_path: Path, spec: str, suffix: str) -> Path:
    target = tmp_path / f"{Path(spec).stem}.{suffix}"
    assert main(["datasheet", str(SPECS / spec), "-o", str(target)]) == 0
    return target


@pytest.mark.parametrize("spec", sorted(EXAMPLES))
def test_html_sheet_renders_in_chromium(spec: str, tmp_path: Path) -> None:
    chromium = need("chromium", "chromium")
    html = sheet(tmp_path, spec, "html")
    common = [
        chromium,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        f"--user-data-dir={tmp_path / 'profile'}",
    ]
    dom = run(*common, "--dump-dom", html.as_uri())
    name, document_id, _ = EXAMPLES[spec]
    assert name in dom and document_id in dom
    assert dom.count("<tbody>") >= 6  # product, four performance groups, special features
    screenshot = tmp_path / "sheet.png"
    run(*common, f"--screenshot={screenshot}", "--window-size=1200,1600", html.as_uri())
    image = Image.open(screenshot).convert("RGB")
    assert image.size == (1200, 1600)
    assert ink_fraction(screenshot) > 0.03
    accent = int(np.all(np.asarray(image) == ACCENT, axis=-1).sum())
    assert accent > 1000  # the header rule and the table head are drawn
    narrow = [*common, "--window-size=420,900", "--dump-dom"]
    page, window, offenders = overflow(html, tmp_path, lambda uri: run(*narrow, uri))
    assert page <= window, f"{page} px wide in a {window} px window: {offenders}"


@pytest.mark.parametrize("spec", sorted(EXAMPLES))
def test_pdf_sheet_has_its_pages_and_text(spec: str, tmp_path: Path) -> None:
    need("pdftotext", "poppler-utils")
    need("pdftoppm", "poppler-utils")
    need("pdfinfo", "poppler-utils")
    pdf = sheet(tmp_path, spec, "pdf")
    info = run("pdfinfo", str(pdf))
    assert re.search(r"^Pages:\s+2$", info, re.MULTILINE)
    assert re.search(r"^Page size:\s+595.276 x 841.89 pts \(A4\)$", info, re.MULTILINE)
    name, document_id, issue = EXAMPLES[spec]
    pages = run("pdftotext", "-layout", str(pdf), "-").split("\f")
    for number, page in enumerate(pages[:2], start=1):
        first_line = " ".join(page.strip().splitlines()[0].split())
        assert first_line.startswith(f"{document_id} issue {issue}")  # every page's header
        assert f"Page {number} of 2" in page
    text = " ".join(" ".join(pages).split())
    assert name in text
    for label in ("ARW", "AWN", "RRW", "Rate flicker", "Special features", "Axes dependency"):
        assert label in text
    run("pdftoppm", "-png", "-r", "60", str(pdf), str(tmp_path / "page"))
    pngs = sorted(tmp_path.glob("page-*.png"))
    assert len(pngs) == 2
    assert all(ink_fraction(png) > 0.02 for png in pngs)
