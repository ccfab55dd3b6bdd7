"""The clause catalogue and glossary against the text of ECSS-E-ST-60-21C and the metric table.

The completeness tests read the standard from ``<project root>/../shared/ECSS-E-ST-60-21C.txt``
(or the file named by ``ECSSGYRO_STANDARD_TEXT``) and skip, saying so, where it is absent.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterator
from pathlib import Path

import pytest

from ecssgyro.standard import (
    CatalogueError,
    Reference,
    catalogue,
    glossary,
    load_catalogue,
    parse_reference,
)
from ecssgyro.standard.metrics import METRICS
from ecssgyro.standard.model import CLAUSE_ID, section_of

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "ecssgyro" / "standard"
STANDARD_NAME = "ECSS-E-ST-60-21C.txt"

#: Lettered clauses whose numbered items are the steps of one measurement procedure, not
#: requirements of their own: the catalogue has the lettered clause only.
PROCEDURES = frozenset(
    {
        "5.4.2.3.2d",
        "5.4.2.3.2e",
        "5.4.2.3.2f",
        "5.4.4.3j",
        "5.4.4.3k",
        "5.4.4.3l",
        "5.4.5.3c",
        "5.4.5.3d",
    }
)


def _standard_path() -> Path | None:
    override = os.environ.get("ECSSGYRO_STANDARD_TEXT")
    candidates = [Path(override)] if override else []
    # the main checkout sits beside shared/; a git worktree one level further down
    candidates += [
        ROOT.parent / "shared" / STANDARD_NAME,
        ROOT.parent.parent / "shared" / STANDARD_NAME,
    ]
    return next((path for path in candidates if path.is_file()), None)


@pytest.fixture(scope="module")
def standard_text() -> str:
    path = _standard_path()
    if path is None:
        pytest.skip(
            f"the standard's text is absent: put it at {ROOT.parent / 'shared'}/"
            f"{STANDARD_NAME} or name it in ECSSGYRO_STANDARD_TEXT"
        )
    return path.read_text(encoding="utf-8", errors="replace")


# --- reading the standard's text -----------------------------------------------------------

_HEADING = re.compile(
    r"^(?:#{1,6}\s*)?\*{0,2}\s*(?P<number>\d+(?:\.\d+)+|A\.\d+(?:\.\d+)*)\s+(?P<heading>[A-Z][^.]*?)\*{0,2}$"
)
_ANNEX_ITEM = re.compile(r"^(?:#{1,6}\s*)?\*{0,2}\s*<(?P<n>\d)>\s+(?P<heading>.+?)\*{0,2}$")
_LETTER = re.compile(r"^\s*(?:-\s+)?(?P<letter>[a-z])\.\s+\S")
_NUMBER = re.compile(r"^\s*(?:-\s+)?(?P<number>\d{1,2})\.\s+\S")
_PAREN = re.compile(r"^\s*(?:-\s+)?\((?P<letter>[a-z])\)\s+\S")


def _in_scope(section: str) -> bool:
    """Clauses 4.2 to 4.13, 5.1 to 5.5 and A.2.1 <1> to <6>."""
    if section.startswith("A.2.1<"):
        return True
    chapter, _, rest = section.partition(".")
    top = int(rest.split(".")[0]) if rest else 0
    return (chapter == "4" and 2 <= top <= 13) or (chapter == "5" and 1 <= top <= 5)


def _walk(text: str) -> Iterator[tuple[str, str, str]]:
    """Yield ("heading", number, heading) and ("item", id, section) in the order of the text.

    Headings are markdown lines (``#``) or bold lines; the table of contents, whose lines are
    neither, is passed over. Reading stops at Annex B.
    """
    section: str | None = None
    letter = number = None
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("#") and "Annex B" in stripped:
            return
        if stripped.startswith(("#", "**")):
            heading = _HEADING.match(stripped)
            if heading:
                section, letter, number = heading["number"], None, None
                yield "heading", section, heading["heading"].strip(" *")
                continue
            annex = _ANNEX_ITEM.match(stripped)
            if annex and section is not None and section.startswith("A.2.1"):
                section, letter, number = f"A.2.1<{annex['n']}>", None, None
                yield "heading", section, annex["heading"].strip(" *")
                continue
        if section is None or not _in_scope(section):
            continue
        if match := _LETTER.match(line):
            letter, number = match["letter"], None
            yield "item", f"{section}{letter}", section
        elif (match := _NUMBER.match(line)) and letter:
            number = match["number"]
            yield "item", f"{section}{letter}.{number}", section
        elif (match := _PAREN.match(line)) and number:
            yield "item", f"{section}{letter}.{number}({match['letter']})", section


def _text_items(text: str) -> list[str]:
    return [key for what, key, _ in _walk(text) if what == "item"]


def _expected_ids(text: str) -> list[str]:
    """Every item of the text that deserves an entry: all but the steps of a procedure."""
    return [i for i in _text_items(text) if _parent(i) not in PROCEDURES]


def _parent(clause_id: str) -> str | None:
    match = CLAUSE_ID.match(clause_id)
    assert match, clause_id
    return f"{match['section']}{match['letter']}" if match["item"] else None


# --- completeness against the text ---------------------------------------------------------


def test_the_text_parser_sees_every_letter_and_number_in_sequence(standard_text: str) -> None:
    """A guard on the parser itself: a and b and c, 1 and 2 and 3, with nothing skipped."""
    previous: dict[str, str] = {}
    for clause_id in _text_items(standard_text):
        match = CLAUSE_ID.match(clause_id)
        assert match, clause_id
        if match["subitem"]:
            key, value, first = clause_id[: clause_id.index("(")], match["subitem"], "a"
        elif match["item"]:
            key, value, first = f"{match['section']}{match['letter']}", match["item"], "1"
        else:
            key, value, first = match["section"], match["letter"], "a"
        expected = (
            first
            if key not in previous
            else (str(int(previous[key]) + 1) if value.isdigit() else chr(ord(previous[key]) + 1))
        )
        assert value == expected, f"{clause_id}: expected item {expected} after {previous.get(key)}"
        previous[key] = value
    assert len(_text_items(standard_text)) > 250


def test_every_item_of_the_standard_has_an_entry(standard_text: str) -> None:
    missing = sorted(set(_expected_ids(standard_text)) - set(catalogue().ids))
    assert not missing, f"clauses of the standard with no catalogue entry: {missing}"


def test_no_entry_the_standard_does_not_have(standard_text: str) -> None:
    extra = sorted(set(catalogue().ids) - set(_expected_ids(standard_text)))
    assert not extra, f"catalogue entries the standard does not have: {extra}"


def test_entries_follow_the_standard_order(standard_text: str) -> None:
    assert list(catalogue().ids) == _expected_ids(standard_text)


def test_procedure_steps_left_out_are_really_steps(standard_text: str) -> None:
    """Each procedure clause exists, has numbered steps in the text, and has an entry."""
    items = _text_items(standard_text)
    for clause_id in PROCEDURES:
        assert clause_id in catalogue()
        assert f"{clause_id}.1" in items, f"{clause_id} has no numbered steps in the text"


def test_section_headings_are_the_standard_ones(standard_text: str) -> None:
    text_headings = {n: h for what, n, h in _walk(standard_text) if what == "heading"}
    book = catalogue()
    for section in book.sections:
        if "." not in section.number:  # chapter and annex titles stand on lines of their own
            assert section.heading in standard_text, section
            continue
        assert text_headings.get(section.number) == section.heading, section.number
    for clause in book:
        assert book.heading(clause.section) == clause.heading


# --- own words -----------------------------------------------------------------------------


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9]+", text.lower())


def _shingles(text: str, size: int = 10) -> set[str]:
    words = _words(text)
    return {" ".join(words[i : i + size]) for i in range(len(words) - size + 1)}


def test_no_title_or_summary_repeats_the_standard(standard_text: str) -> None:
    standard = _shingles(standard_text)
    copied = [c.id for c in catalogue() if _shingles(f"{c.title}\n{c.summary}") & standard]
    assert not copied, f"titles or summaries that repeat 10 words of the standard: {copied}"


def test_no_definition_repeats_the_standard(standard_text: str) -> None:
    standard = _shingles(standard_text)
    copied = [t.id for t in glossary().terms if _shingles(t.definition) & standard]
    assert not copied, f"definitions that repeat 10 words of the standard: {copied}"


@pytest.mark.parametrize("name", ["catalogue.yaml", "glossary.yaml"])
def test_the_yaml_files_repeat_no_ten_words_of_the_standard(standard_text: str, name: str) -> None:
    """The project hook's rule, applied to the whole file, comments and headings included."""
    hits = _shingles((PACKAGE / name).read_text(encoding="utf-8")) & _shingles(standard_text)
    assert not hits, f"{name} repeats the standard: {sorted(hits)[:3]}"


def test_titles_are_short_and_every_customer_clause_has_a_summary() -> None:
    for clause in catalogue():
        assert 2 <= len(clause.title) <= 72, clause.id
        assert not clause.title.endswith("."), clause.id
    unexplained = [
        c.id
        for c in catalogue()
        if (c.actor == "customer" or c.customer_specifies) and not c.summary
    ]
    assert not unexplained, f"customer clauses without a summary: {unexplained}"


# --- references and metrics ----------------------------------------------------------------


def test_every_customer_clause_names_what_fulfils_it() -> None:
    for clause in catalogue():
        if clause.actor == "customer" or clause.customer_specifies:
            assert clause.fulfilled_by, clause.id


def test_every_metric_a_reference_names_exists() -> None:
    names = {metric.name for metric in METRICS}
    for clause in catalogue():
        for reference in clause.fulfilled_by:
            if reference.kind == "field":
                continue
            assert any(reference.matches_metric(n) for n in names), (clause.id, str(reference))
            if "*" not in reference.target:
                assert reference.target in names, (clause.id, str(reference))


def test_every_metric_traces_to_a_catalogue_clause_that_names_it() -> None:
    book = catalogue()
    for metric in METRICS:
        if metric.name == "statement":
            continue
        for clause_id in (metric.clause, *metric.also):
            assert clause_id in book, f"{metric.name}: no clause {clause_id}"
        own = book[metric.clause]
        assert any(r.matches_metric(metric.name) for r in own.fulfilled_by), (
            f"{metric.clause} does not list {metric.name} in fulfilled_by"
        )


def test_references_round_trip_through_the_parser() -> None:
    for clause in catalogue():
        for reference in clause.fulfilled_by:
            assert parse_reference(str(reference)) == reference


def test_field_references_expose_their_path() -> None:
    """The lead's model test walks these paths through the pydantic spec model."""
    reference = parse_reference("field:conditions.*.temperature_range")
    assert reference == Reference("field", "conditions.*.temperature_range")
    assert reference.path == ("conditions", "*", "temperature_range")
    paths = {r.path for c in catalogue() for r in c.fulfilled_by if r.kind == "field"}
    assert ("timing", "measurement_frequency") in paths
    assert all(segment for path in paths for segment in path)


def test_each_references_carry_glob_and_attribute() -> None:
    reference = parse_reference("each:bias.*:confidence_level")
    assert (reference.kind, reference.target, reference.attribute) == (
        "each",
        "bias.*",
        "confidence_level",
    )
    assert reference.matches_metric("bias.repeatability.switch-on")
    assert not reference.matches_metric("noise.arw")
    with pytest.raises(ValueError):
        _ = reference.path


@pytest.mark.parametrize(
    "text",
    [
        "",
        "field:",
        "field:Outputs",
        "field:a..b",
        "metric:",
        "metric:Bias",
        "each:bias.*",
        "each:bias.*:",
        "each::confidence_level",
        "spec:bias",
        "field:a b",
    ],
)
def test_malformed_references_are_refused(text: str) -> None:
    with pytest.raises(CatalogueError, match="malformed reference"):
        parse_reference(text)


# --- precise facts the rest of the project relies on ---------------------------------------


@pytest.mark.parametrize(
    ("clause_id", "actor", "form", "kind", "methods"),
    [
        ("4.2.1a", "unit", "shall", "functional", ()),
        ("4.2.1g", "customer", "shall", "functional", ()),
        ("4.2.1i", "both", "shall", "functional", ()),
        ("4.2.2a", "supplier", "shall", "verification", ("test",)),
        ("4.6.1a", "supplier", "shall", "functional", ()),
        ("4.6.2d", "customer", "shall", "functional", ()),
        ("4.13.2a", "both", "shall", "verification", ()),
        ("4.5.1a", "unit", "shall", "functional", ()),
        ("4.7.2a", "supplier", "shall", "verification", ("test",)),
        ("5.1.2b", "both", "shall", "general", ()),
        ("5.2k", "customer", "shall", "verification", ()),
        ("5.3a.1(a)", "customer", "shall", "general", ()),
        ("5.3b", "customer", "shall", "general", ()),
        ("5.4.3.2b.3", "unit", "shall", "performance", ()),
        ("5.4.5.1d", "supplier", "shall", "verification", ("test",)),
        ("5.4.6.2.1a", "unit", "shall", "functional", ()),
        ("5.4.2.2.2a", "customer", "shall", "performance", ()),
        ("5.4.6.3a", "supplier", "should", "verification", ("analysis",)),
        ("5.4.6.3b", "supplier", "may", "verification", ("test",)),
        ("5.4.8.2b", "customer", "may", "performance", ()),
        ("5.4.12.2a", "supplier", "should", "verification", ("analysis",)),
        ("5.5a", "customer", "may", "general", ()),
        ("5.5g", "supplier", "may", "general", ()),
        ("A.2.1<4>b.1", "supplier", "shall", "DRD", ()),
    ],
)
def test_actor_form_kind_and_method_of_key_clauses(
    clause_id: str, actor: str, form: str, kind: str, methods: tuple[str, ...]
) -> None:
    clause = catalogue()[clause_id]
    assert (clause.actor, clause.form, clause.kind, clause.verification) == (
        actor,
        form,
        kind,
        methods,
    )


def test_the_only_non_shall_clauses() -> None:
    forms = {c.id: c.form for c in catalogue() if c.form != "shall"}
    assert forms == {
        "5.4.6.3a": "should",
        "5.4.6.3b": "may",
        "5.4.8.2b": "may",
        "5.4.8.2b.1": "may",
        "5.4.8.2b.2": "may",
        "5.4.8.2b.3": "may",
        "5.4.8.2b.4": "may",
        "5.4.12.2a": "should",
        "5.5a": "may",
        "5.5g": "may",
    }


def test_customer_clauses_are_what_a_spec_has_to_give() -> None:
    book = catalogue()
    given = {c.id for c in book.customer_clauses()}
    assert {"4.2.1g", "4.3.1a", "4.5.1a", "4.13.1e", "5.3a.7", "5.4.3.2b.3", "5.4.9.1a"} <= given
    assert not given & {"5.5a", "5.4.8.2b", "4.2.1a", "5.2a"}  # optional or not the customer's
    assert all(c.form == "shall" for c in book.customer_clauses())


def test_options_of_an_or_list_leave_the_obligation_to_their_parent() -> None:
    book = catalogue()
    alternatives = {c.id for c in book if c.alternative}
    assert alternatives == {
        "4.9.1d.1",
        "4.9.1d.2",
        "4.9.1d.3",
        "5.4.3.2a.1",
        "5.4.3.2a.2",
        "5.4.3.2a.3",
    }
    for clause_id in alternatives:
        clause = book[clause_id]
        assert not clause.customer_specifies and clause.fulfilled_by
        assert book[clause.parent or ""].customer_specifies
        assert set(clause.fulfilled_by) <= set(book[clause.parent or ""].fulfilled_by)


def test_numbered_items_listed_in_the_brief_are_there() -> None:
    book = catalogue()
    counts = {
        parent: len(book.items_of(parent))
        for parent in [
            "4.2.1d",
            "4.5.1i",
            "4.8.1a",
            "4.9.1a",
            "4.9.1d",
            "5.3a",
            "5.3a.1",
            "5.4.3.2a",
            "5.4.3.2b",
            "5.4.8.2b",
            "5.5f",
            "A.2.1<4>b",
            "A.2.1<6>a",
        ]
    }
    assert counts == {
        "4.2.1d": 4,
        "4.5.1i": 2,
        "4.8.1a": 2,
        "4.9.1a": 4,
        "4.9.1d": 3,
        "5.3a": 11,
        "5.3a.1": 3,
        "5.4.3.2a": 3,
        "5.4.3.2b": 6,
        "5.4.8.2b": 4,
        "5.5f": 14,
        "A.2.1<4>b": 2,
        "A.2.1<6>a": 2,
    }


# --- the catalogue as a data structure -----------------------------------------------------


def _natural_key(clause_id: str) -> tuple[object, ...]:
    match = CLAUSE_ID.match(clause_id)
    assert match, clause_id
    section = match["section"]
    if section.startswith("A"):
        numbers: tuple[int, ...] = (99, int(section[-2]))
    else:
        numbers = tuple(int(n) for n in section.split("."))
    return (numbers, match["letter"], int(match["item"] or 0), match["subitem"] or "")


def test_ids_are_unique_well_formed_and_in_order() -> None:
    ids = catalogue().ids
    assert len(ids) == len(set(ids)) == len(catalogue().clauses)
    assert list(ids) == sorted(ids, key=_natural_key)
    for clause in catalogue():
        assert section_of(clause.id) == clause.section


def test_lookups() -> None:
    book = catalogue()
    assert book["5.5f.12"].title
    assert book.get("9.9z") is None and "9.9z" not in book
    with pytest.raises(KeyError, match="no clause"):
        book["9.9z"]
    assert book.heading("5.4.2.2.3") == "Bias repeatability"
    assert {c.id for c in book.in_section("5.4.2.2.3")} == {
        "5.4.2.2.3a",
        "5.4.2.2.3b",
        "5.4.2.2.3c",
        "5.4.2.2.3d",
    }
    assert all(c.id.startswith("5.4.2") for c in book.in_section("5.4.2"))
    assert book["5.3a.1(b)"].parent == "5.3a.1" and book["5.3a.1"].parent == "5.3a"
    assert book is catalogue()  # read once


def test_grep_is_case_insensitive_and_searches_references() -> None:
    book = catalogue()
    hits = {c.id for c in book.grep("RANDOM WALK")}
    assert {"5.4.3.2b.3", "5.4.3.2b.5"} <= hits
    assert "5.4.2.2.5a" in {c.id for c in book.grep("metric:bias.thermal-sensitivity")}
    assert book.grep("no such words anywhere") == ()


def test_the_catalogue_is_frozen() -> None:
    clause = catalogue()["4.2.1a"]
    with pytest.raises(AttributeError):
        clause.title = "changed"  # type: ignore[misc]


# --- a malformed catalogue gets a clear error ----------------------------------------------

_GOOD = """\
standard: {id: ECSS-E-ST-60-21C, title: Gyro, date: "2017-02-15"}
sections:
- section: "4.2.1"
  heading: Operating modes functional requirements
  clauses:
  - id: 4.2.1a
    title: A mode
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [field:modes.transitions]
"""


def test_a_small_catalogue_loads() -> None:
    book = load_catalogue(_GOOD, "small.yaml")
    assert book.ids == ("4.2.1a",) and book["4.2.1a"].customer_specifies


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("    kind: functional", "    kind: functionnal"), "'kind' is 'functionnal'"),
        (("    form: shall", "    from: shall"), "did you mean 'form'"),
        (("    actor: customer", "    actor: vendor"), "'actor' is 'vendor'"),
        (("[field:modes.transitions]", "[feld:modes]"), "malformed reference"),
        (("[field:modes.transitions]", "[metric:bias.nonexistent]"), "names no metric"),
        (("    fulfilled_by: [field:modes.transitions]\n", ""), "fulfilled_by is empty"),
        (("  - id: 4.2.1a", "  - id: 4.2.2a"), "its id names 4.2.2"),
        (("  - id: 4.2.1a", "  - id: 4.2.1"), "malformed clause id"),
        (("  - id: 4.2.1a", "  - id: 4.2.1a.1"), "before its parent"),
        (("    title: A mode", "    title: ''"), "'title' is empty"),
        (
            ("    form: shall", "    form: shall\n    customer_specifies: false"),
            "always for the spec",
        ),
        (
            ("    form: shall", "    form: shall\n    verification: [testing]"),
            "verification method",
        ),
        (("    form: shall", "    form: shall\n    alternative: true"), "only a numbered item"),
        (("    form: shall", "    form: shall\n    alternative: yes please"), "not true or false"),
        (("sections:", "section:"), "did you mean 'sections'"),
        (('section: "4.2.1"', "section: 4.2"), "'section' is not text"),
        (("heading: Operating", "heading: [Operating"), "not valid YAML"),
    ],
)
def test_a_malformed_catalogue_is_refused_with_its_line(
    change: tuple[str, str], message: str
) -> None:
    old, new = change
    assert old in _GOOD
    with pytest.raises(CatalogueError, match=re.escape(message)) as raised:
        load_catalogue(_GOOD.replace(old, new, 1), "bad.yaml")
    assert raised.value.where is not None and raised.value.where.file == "bad.yaml"
    assert raised.value.where.line is not None


def test_a_clause_listed_twice_is_refused() -> None:
    twice = _GOOD + _GOOD[_GOOD.index("  - id: 4.2.1a") :]
    with pytest.raises(CatalogueError, match="listed twice"):
        load_catalogue(twice, "bad.yaml")


# --- glossary ------------------------------------------------------------------------------

_TERM = re.compile(r"^(?:#{1,6}\s*)?\*{0,2}\s*(3\.2\.\d+)\s+(.+?)\*{0,2}$")


def test_glossary_has_every_term_of_3_2(standard_text: str) -> None:
    in_text = {}
    for line in standard_text.splitlines():
        if match := _TERM.match(line.strip()):
            term = match[2].strip(" *")
            abbreviation = re.search(r"\(([A-Z]+)\)$", term)
            in_text[match[1]] = (
                re.sub(r"\s*\([A-Z]+\)$", "", term),
                abbreviation[1] if abbreviation else None,
            )
    terms = {t.id: (t.term, t.abbreviation) for t in glossary().terms}
    assert terms == in_text
    assert [t.id for t in glossary().terms] == [f"3.2.{n}" for n in range(1, 35)]


def test_glossary_has_every_abbreviation_of_3_3(standard_text: str) -> None:
    table = standard_text[standard_text.index("## 3.3 Abbreviated terms") :]
    table = table[: table.index("Functional requirements")]
    in_text = set(re.findall(r"^(?:<b>)?([A-Za-z.]+?)(?:</b>)?\t", table, re.M)) - {"Abbreviation"}
    assert {a.abbreviation for a in glossary().abbreviations} == in_text


def test_glossary_lookup() -> None:
    words = glossary()
    assert words.lookup("arw") == words.lookup("3.2.4") == words.lookup("angular random walk")
    assert words.lookup("EGSE") is not None
    assert words.lookup("nothing") is None
