"""The compliance workbook as LibreOffice Calc prints it: converted to PDF by soffice, no word
is drawn over another (wrapped text that its row is too low for runs into the next row), and
the values read as numbers beside their unit.

LibreOffice is a Debian package (libreoffice-calc-nogui) and pdftotext is in poppler-utils;
without them these tests skip and say what to install.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from ecssgyro.io.formats import COMPLIANCE
from ecssgyro.report.matrix import matrix_view
from tests.unit.matrix_helpers import make_results

_WORD = re.compile(
    r'xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">([^<]*)</word>'
)
Box = tuple[float, float, float, float, str]


def _soffice() -> str:
    for name in ("soffice", "libreoffice"):
        found = shutil.which(name)
        if found:
            return found
    pytest.skip(
        "LibreOffice missing: apt-get install --no-install-recommends libreoffice-calc-nogui"
    )


def _pages(pdf: Path) -> list[list[Box]]:
    if shutil.which("pdftotext") is None:
        pytest.skip("pdftotext missing: apt-get install poppler-utils")
    text = subprocess.run(
        ["pdftotext", "-bbox", str(pdf), "-"], capture_output=True, text=True, check=True
    ).stdout
    return [
        [(float(a), float(b), float(c), float(d), w) for a, b, c, d, w in _WORD.findall(page)]
        for page in text.split("<page ")[1:]
    ]


def _overlaps(words: list[Box]) -> list[tuple[str, str]]:
    """Pairs of words whose boxes cross by more than a third of a line's height."""
    found = []
    ordered = sorted(words)
    for index, first in enumerate(ordered):
        for second in ordered[index + 1 :]:
            if second[0] >= first[2]:
                break
            across = min(first[2], second[2]) - max(first[0], second[0])
            down = min(first[3], second[3]) - max(first[1], second[1])
            line = min(first[3] - first[1], second[3] - second[1])
            if across > 0.5 and down > line / 3:
                found.append((first[4], second[4]))
    return found


@pytest.fixture(scope="module")
def printed(tmp_path_factory: pytest.TempPathFactory) -> list[list[Box]]:
    soffice = _soffice()
    folder = tmp_path_factory.mktemp("libreoffice")
    workbook = folder / "matrix.xlsx"
    workbook.write_bytes(COMPLIANCE.by_name["xlsx"].render(matrix_view(make_results())))
    profile = (folder / "profile").as_uri()  # its own profile: no clash with a running office
    subprocess.run(
        [
            soffice,
            f"-env:UserInstallation={profile}",
            "--headless",
            "--convert-to",
            "pdf",
            "--outdir",
            str(folder),
            str(workbook),
        ],
        check=True,
        capture_output=True,
        timeout=180,
    )
    return _pages(folder / "matrix.pdf")


def test_no_wrapped_text_runs_into_the_next_row(printed: list[list[Box]]) -> None:
    assert len(printed) > 3
    overlapping = [
        (number, pair) for number, page in enumerate(printed, 1) for pair in _overlaps(page)
    ]
    assert not overlapping, overlapping[:10]


def test_values_print_as_numbers_beside_their_unit(printed: list[list[Box]]) -> None:
    words = [box[4] for page in printed for box in page]
    assert "[Unit]" in words and "deg/sqrt(h)" in words
    assert "0.002" in words and "0.001" in words  # R-ARW's value and margin, as cells
