"""The HTML of `ecssgyro diff` and `ecssgyro compare` as a reader sees it in headless Chromium:
a page with ink on it, the facts in the DOM the browser built, and tables that scroll in
their own box on a phone-wide window rather than the page."""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from tests.conftest import SPECS
from tests.e2e.narrow import overflow
from tests.e2e.test_reports_rendered import _browser, _ink

OLD = str(SPECS / "fog-geo-3axis-2.0.yaml")
NEW = str(SPECS / "fog-geo-3axis.yaml")
CANDIDATES = [str(p) for p in sorted((SPECS / "candidates").glob("*.yaml"))]


@pytest.fixture(scope="module")
def pages(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("diff-compare")
    out = {"diff": folder / "diff.html", "compare": folder / "compare.html"}
    assert main(["diff", OLD, NEW, "-o", str(out["diff"])]) == 0
    assert main(["compare", NEW, *CANDIDATES, "-o", str(out["compare"])]) == 0
    return out


@pytest.mark.parametrize(
    ("name", "facts"),
    [
        ("diff", ("tightened x 0.667", "GYR-STIM-020", "5.4.13.1a", "To verify again")),
        ("compare", ("Astrix 120-class", "STIM300-class", "margin +0.001 deg/sqrt(h)")),
    ],
)
def test_the_page_renders_with_its_facts(
    pages: dict[str, Path], tmp_path: Path, name: str, facts: tuple[str, ...]
) -> None:
    shot = tmp_path / f"{name}.png"
    _browser(f"--screenshot={shot}", "--window-size=1400,2000", pages[name].as_uri())
    assert _ink(shot) > 0.03, "the screenshot is blank"
    dom = _browser("--dump-dom", pages[name].as_uri()).stdout
    for fact in facts:
        assert fact in dom, fact


@pytest.mark.parametrize("name", ["diff", "compare"])
def test_narrow_window_scrolls_tables_not_the_page(
    pages: dict[str, Path], tmp_path: Path, name: str
) -> None:
    page, window, offenders = overflow(
        pages[name],
        tmp_path,
        lambda uri: _browser("--window-size=420,900", "--dump-dom", uri).stdout,
    )
    assert page <= window, f"{page} px wide in a {window} px window: {offenders}"
