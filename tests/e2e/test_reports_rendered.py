"""End to end: simulate a small campaign, verify it, write every report, then look at them
as a reader would: the HTML in headless Chromium (screenshot, DOM after the filter script,
print to PDF) and the Typst PDFs through pdftoppm and pdftotext.

The browser and poppler tools are Debian packages (chromium, poppler-utils); without them
these tests skip and say what to install.
"""

from __future__ import annotations

import csv
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import openpyxl
import pytest

from ecssgyro.cli.app import main
from ecssgyro.sim.run import simulate_campaign
from ecssgyro.standard import catalogue
from ecssgyro.verify.results import Results
from tests.conftest import SPECS
from tests.e2e.narrow import overflow

FMM = SPECS / "fmm"
STATIC = """\
name: static-20min
role: static
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 1200 s}
"""
CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
)


def _chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        found = shutil.which(name)
        if found:
            return found
    pytest.skip("headless browser missing: apt-get install chromium")


def _need(tool: str) -> None:
    if shutil.which(tool) is None:
        pytest.skip(f"{tool} missing: apt-get install poppler-utils")


def _browser(*arguments: str) -> subprocess.CompletedProcess[str]:
    with tempfile.TemporaryDirectory(prefix="ecssgyro-chromium-") as profile:
        return subprocess.run(
            [_chromium(), *CHROMIUM_FLAGS, f"--user-data-dir={profile}", *arguments],
            capture_output=True,
            text=True,
            timeout=180,
            check=True,
        )


@pytest.fixture(scope="module")
def reports(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("e2e")
    static = folder / "static.yaml"
    static.write_text(STATIC, encoding="utf-8")
    simulate_campaign(
        FMM / "astrix120-fog.yaml",
        [static, FMM / "scale-factor-steps.yaml"],
        folder / "campaign",
        units=2,
        seed=5,
        formats=("npz",),
    )
    results = folder / "results.json"
    code = main(
        [
            "verify",
            str(SPECS / "fog-geo-3axis.yaml"),
            str(folder / "campaign" / "campaign.yaml"),
            "-o",
            str(results),
            "--quiet",
        ]
    )
    assert code in (0, 1)
    out = {"results": results}
    for suffix in ("html", "pdf", "xlsx", "csv", "md"):
        out[suffix] = folder / f"matrix.{suffix}"
        assert main(["report", str(results), "-o", str(out[suffix])]) == 0
    for name, suffix in (("fmm", "pdf"), ("fmm-html", "html")):
        out[name] = folder / f"fmm.{suffix}"
        model = str(FMM / "astrix120-fog.yaml")
        assert main(["fmm-doc", model, "-p", str(static), "-o", str(out[name])]) == 0
    return out


def _results(reports: dict[str, Path]) -> Results:
    return Results.model_validate_json(reports["results"].read_text(encoding="utf-8"))


def _ink(png: Path) -> float:
    """Fraction of pixels that are not (near) white: a blank page is about 0."""
    from PIL import Image

    with Image.open(png) as image:
        grey = image.convert("L")
        histogram = grey.histogram()
    return 1.0 - sum(histogram[245:]) / sum(histogram)


def test_screenshot_shows_the_matrix(reports: dict[str, Path], tmp_path: Path) -> None:
    shot = tmp_path / "matrix.png"
    _browser(f"--screenshot={shot}", "--window-size=1400,2000", reports["html"].as_uri())
    assert shot.is_file()
    assert _ink(shot) > 0.03, "the screenshot is blank"


@pytest.mark.parametrize("name", ["html", "fmm-html"])
def test_narrow_window_scrolls_tables_not_the_page(
    reports: dict[str, Path], tmp_path: Path, name: str
) -> None:
    """On a phone-wide window the wide tables scroll inside their box; nothing else sticks
    out of the page (no overlapping columns, no page that scrolls sideways)."""
    page, window, offenders = overflow(
        reports[name],
        tmp_path,
        lambda uri: _browser("--window-size=420,900", "--dump-dom", uri).stdout,
    )
    assert page <= window, f"{page} px wide in a {window} px window: {offenders}"


def test_filter_script_runs_and_filters(reports: dict[str, Path]) -> None:
    total = len(catalogue())
    dom = _browser("--dump-dom", reports["html"].as_uri()).stdout
    assert f"{total} of {total} clauses shown" in dom
    assert re.search(r'<form class="filters" id="filters"(?! hidden)', dom)
    results = _results(reports)
    non_compliant = sum(1 for c in results.clauses if c.status == "non-compliant")
    filtered = _browser("--dump-dom", reports["html"].as_uri() + "#verdict=NC").stdout
    assert f"{non_compliant} of {total} clauses shown" in filtered


JUMP = """<script>
setTimeout(function () {
  var row = document.getElementById("TARGET");
  var before = row.closest(".filtered-out") ? "hidden" : "shown";
  window.location.hash = "#TARGET";
  setTimeout(function () {
    var after = row.closest(".filtered-out") ? "hidden" : "shown";
    document.body.setAttribute("data-jump", before + " " + after);
  }, 200);
}, 200);
</script>"""


def test_a_link_to_a_filtered_out_row_clears_the_filters(
    reports: dict[str, Path], tmp_path: Path
) -> None:
    """Following a link (an open item, a plot caption) to a row the verdict filter hides
    shows it: the filters are cleared."""
    target = next(r for r in _results(reports).requirements if r.verdict != "non-compliant")
    page = tmp_path / "jump.html"
    html = reports["html"].read_text(encoding="utf-8")
    page.write_text(html.replace("</body>", JUMP.replace("TARGET", f"m-{target.id}") + "</body>"))
    dom = _browser("--virtual-time-budget=3000", "--dump-dom", page.as_uri() + "#verdict=NC")
    assert 'data-jump="hidden shown"' in dom.stdout


def test_printed_html_keeps_every_row(reports: dict[str, Path], tmp_path: Path) -> None:
    """Printing shows the whole matrix even with a filter set."""
    _need("pdftotext")
    printed = tmp_path / "printed.pdf"
    _browser(
        "--no-pdf-header-footer",
        f"--print-to-pdf={printed}",
        reports["html"].as_uri() + "#verdict=NC",
    )
    text = subprocess.run(
        ["pdftotext", str(printed), "-"], capture_output=True, text=True, check=True
    ).stdout
    for result in _results(reports).requirements:
        assert result.id in text, result.id


def _pages(pdf: Path) -> int:
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True, check=True).stdout
    found = re.search(r"^Pages:\s+(\d+)$", info, re.MULTILINE)
    assert found is not None
    return int(found.group(1))


@pytest.mark.parametrize("name", ["pdf", "fmm"])
def test_pdf_pages_render(reports: dict[str, Path], tmp_path: Path, name: str) -> None:
    _need("pdftoppm")
    _need("pdfinfo")
    pdf = reports[name]
    pages = _pages(pdf)
    assert pages >= 3
    subprocess.run(
        ["pdftoppm", "-png", "-r", "60", str(pdf), str(tmp_path / "page")], check=True, timeout=300
    )
    images = sorted(tmp_path.glob("page-*.png"))
    assert len(images) == pages
    assert all(_ink(image) > 0.005 for image in images), "a page is blank"


def test_matrix_pdf_text(reports: dict[str, Path]) -> None:
    _need("pdftotext")
    text = subprocess.run(
        ["pdftotext", str(reports["pdf"]), "-"], capture_output=True, text=True, check=True
    ).stdout
    results = _results(reports)
    assert results.spec.id and results.spec.id in text
    assert f"Page 1 of {_pages(reports['pdf'])}" in text
    for result in results.requirements:
        assert result.id in text, result.id
    for clause in catalogue():
        assert clause.id in text, clause.id


def test_spreadsheets_read_back(reports: dict[str, Path]) -> None:
    results = _results(reports)
    book = openpyxl.load_workbook(reports["xlsx"])
    vcd = book["VCD"]
    assert [row[0].value for row in vcd.iter_rows(min_row=2)] == [
        r.id for r in results.requirements
    ]
    with reports["csv"].open(encoding="utf-8", newline="") as handle:
        rows = list(csv.reader(handle))
    assert [row[0] for row in rows[1:]] == [r.id for r in results.requirements]
