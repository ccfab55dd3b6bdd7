"""`ecssgyro clauses`: the listing, the search, the JSON and the summary."""

from __future__ import annotations

import json

import pytest

from ecssgyro.cli.app import main
from ecssgyro.standard import catalogue


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(["clauses", *args])
    out, err = capsys.readouterr()
    return code, out, err


def test_text_lists_every_clause_with_actor_form_and_title(
    capsys: pytest.CaptureFixture[str],
) -> None:
    code, out, _ = run(capsys)
    assert code == 0
    lines = out.splitlines()
    rows = [line.split() for line in lines if line.startswith("  ")]
    assert [row[0] for row in rows] == list(catalogue().ids)
    row = next(r for r in rows if r[0] == "4.2.1g")
    assert row[1:4] == ["customer", "shall", "spec"]
    assert "Mode transitions and transients" in next(line for line in lines if "4.2.1g" in line)
    assert "4.2.1 Operating modes functional requirements" in lines
    assert lines[-1].startswith(f"{len(catalogue())} clauses")


def test_grep_filters(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "--grep", "random walk")
    ids = [line.split()[0] for line in out.splitlines() if line.startswith("  ")]
    assert code == 0
    assert ids == [c.id for c in catalogue().grep("random walk")]
    assert "5.4.3.2b.3" in ids and "4.2.1a" not in ids


def test_grep_without_a_match_says_so(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "--grep", "zzz-nothing")
    assert code == 0 and out == ""
    assert "no clause matches 'zzz-nothing'" in err


def test_json_is_complete(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "--format", "json")
    assert code == 0
    document = json.loads(out)
    assert document["standard"] == "ECSS-E-ST-60-21C"
    clauses = document["clauses"]
    assert [c["id"] for c in clauses] == list(catalogue().ids)
    entry = next(c for c in clauses if c["id"] == "5.4.2.1a")
    assert entry == {
        "id": "5.4.2.1a",
        "section": "5.4.2.1",
        "heading": "General requirements",
        "title": catalogue()["5.4.2.1a"].title,
        "summary": catalogue()["5.4.2.1a"].summary,
        "kind": "general",
        "form": "shall",
        "actor": "customer",
        "verification": [],
        "fulfilled_by": ["each:bias.*:confidence_level"],
        "alternative": False,
        "customer_specifies": True,
    }


def test_json_grep(capsys: pytest.CaptureFixture[str]) -> None:
    _, out, _ = run(capsys, "--grep", "5.4.6.3", "--format", "json")
    ids = [c["id"] for c in json.loads(out)["clauses"]]
    assert ids == ["5.4.6.3a", "5.4.6.3b"]


def test_summary_counts_per_chapter_kind_actor_form(capsys: pytest.CaptureFixture[str]) -> None:
    book = catalogue()
    code, out, _ = run(capsys, "--summary")
    assert code == 0
    assert f"{len(book)} clauses, {len(book.customer_clauses())} for the spec to give" in out
    for heading in ("by chapter", "by kind", "by actor", "by form"):
        assert heading in out
    counts = {
        " ".join(line.split()[:-1]): int(line.split()[-1])
        for line in out.splitlines()
        if line.startswith("  ")
    }
    assert counts["4 Functional requirements"] == len(book.in_section("4"))
    assert counts["should"] == sum(c.form == "should" for c in book)
    assert counts["customer"] == sum(c.actor == "customer" for c in book)
    assert counts["DRD"] == len(book.in_section("A"))


def test_summary_as_json_adds_up(capsys: pytest.CaptureFixture[str]) -> None:
    _, out, _ = run(capsys, "--summary", "--format", "json")
    summary = json.loads(out)["summary"]
    for group in ("chapter", "kind", "actor", "form"):
        assert sum(summary[group].values()) == summary["clauses"] == len(catalogue())
    assert summary["chapter"] == {"4": 82, "5": 196, "A": 17}


def test_summary_of_a_search(capsys: pytest.CaptureFixture[str]) -> None:
    _, out, _ = run(capsys, "--grep", "misalignment", "--summary", "--format", "json")
    summary = json.loads(out)["summary"]
    assert summary["clauses"] == len(catalogue().grep("misalignment"))


def test_an_unknown_format_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(capsys, "--format", "xml")
    assert code == 2
    assert "xml" in err
