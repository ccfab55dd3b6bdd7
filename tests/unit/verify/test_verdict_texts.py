"""The small wording rules of the verdict justifications."""

from __future__ import annotations

from ecssgyro.verify.engine import _lower_first, _statistics_note
from ecssgyro.verify.procedures.base import article


def test_statistics_note_in_words() -> None:
    assert _statistics_note("max", "ensemble") == "largest value over the units"
    assert _statistics_note("peak-to-peak", "temporal") == "peak to peak over time"
    assert _statistics_note("95%", "mixed") == "95% bound over units and time"


def test_articles_and_titles_inside_sentences() -> None:
    assert [article(w) for w in ("irradiation", "mechanical", "thermal-vacuum")] == [
        "an",
        "a",
        "a",
    ]
    assert _lower_first("Bias magnetic sensitivity") == "bias magnetic sensitivity"
    assert _lower_first("ARW") == "ARW"


def test_verify_table_cells_show_the_limit_side_and_honest_margins() -> None:
    from ecssgyro.cli.verify import _limit_cell
    from ecssgyro.report.texts import margin_percent_text as _margin_cell

    assert _limit_cell("10 Hz", "lower") == ">= 10 Hz"
    assert _limit_cell("0.01 deg/h", "upper") == "<= 0.01 deg/h"
    assert [_margin_cell(p) for p in (99.97, 99.9999, 100.0, 41.2, 0.04, -27.0)] == [
        "+99.97 %",
        "+99.99 %",
        "+100 %",
        "+41 %",
        "+0.04 %",
        "-27 %",
    ]


def test_a_ratio_just_past_the_template_does_not_print_as_the_template() -> None:
    """A template met at 1.0024 x its points read '1 x template does not meet the template'."""
    from ecssgyro.verify.engine import _apart_from

    assert [_apart_from(v, 1.0) for v in (1.0024, 0.99996, 1.0, 0.438, 2.5)] == [
        "1.002",
        "0.99996",
        "1",
        "0.438",
        "2.5",
    ]
