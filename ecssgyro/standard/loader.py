"""Read the catalogue and glossary packaged with ecssgyro, once, and check them thoroughly.

The YAML files sit next to this module and are read through importlib.resources, so they are
found in an editable install and in a wheel alike. A malformed entry raises `CatalogueError`
naming the file, the line and the field; the tests load the real files, so such a defect
never reaches a user.
"""

from __future__ import annotations

import difflib
import functools
import importlib.resources
from typing import Any, TypeVar

import yaml

from ecssgyro.core.errors import Location
from ecssgyro.standard.model import (
    ACTORS,
    FORMS,
    KINDS,
    METHODS,
    Abbreviation,
    Catalogue,
    CatalogueError,
    Clause,
    Glossary,
    Reference,
    Section,
    Term,
    parent_of,
    parse_reference,
    section_of,
)

CATALOGUE_FILE = "catalogue.yaml"
GLOSSARY_FILE = "glossary.yaml"

_LINE = "__line__"
_Choice = TypeVar("_Choice", bound=str)


try:  # libyaml's safe loader is ten times faster; both build only plain data
    from yaml import CSafeLoader as _SafeLoader
except ImportError:  # pragma: no cover - PyYAML built without libyaml
    from yaml import SafeLoader as _SafeLoader  # type: ignore[assignment]


class _LineLoader(_SafeLoader):
    """A safe loader that remembers the line of every mapping, for error messages."""


def _mapping_with_line(loader: _LineLoader, node: yaml.MappingNode) -> dict[str, Any]:
    mapping: dict[str, Any] = loader.construct_mapping(node, deep=True)  # type: ignore[assignment]
    mapping[_LINE] = node.start_mark.line + 1
    return mapping


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping_with_line)


def _read(source: str, text: str) -> dict[str, Any]:
    try:
        data = yaml.load(text, Loader=_LineLoader)  # a safe loader (subclass)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = Location(source, mark.line + 1, mark.column + 1) if mark else Location(source)
        problem = getattr(error, "problem", None) or str(error).splitlines()[0]
        raise CatalogueError(f"not valid YAML: {problem}", where=where) from None
    if not isinstance(data, dict):
        raise CatalogueError("the top level is not a mapping", where=Location(source))
    return data


class _Entry:
    """One YAML mapping being read: typed access to its keys, errors that say where."""

    def __init__(self, source: str, data: Any, what: str, line: int | None = None):
        if not isinstance(data, dict):
            raise CatalogueError(f"{what} is not a mapping", where=Location(source, line))
        self.source = source
        self.data: dict[str, Any] = data
        self.what = what
        self.line: int | None = data.get(_LINE, line)

    def error(self, message: str, hint: str | None = None) -> CatalogueError:
        return CatalogueError(
            f"{self.what}: {message}", where=Location(self.source, self.line), hint=hint
        )

    def only(self, allowed: set[str]) -> None:
        for key in self.data:
            if key != _LINE and key not in allowed:
                close = difflib.get_close_matches(str(key), sorted(allowed), n=1)
                hint = f"did you mean {close[0]!r}?" if close else f"known keys: {sorted(allowed)}"
                raise self.error(f"unknown key {key!r}", hint)

    def text(self, key: str, *, required: bool = True) -> str:
        value = self.data.get(key)
        if value is None:
            if required:
                raise self.error(f"missing {key!r}")
            return ""
        if not isinstance(value, str):
            # an unquoted 4.10 would read as the number 4.1: numbers are refused, not converted
            raise self.error(f"{key!r} is not text", hint="quote it")
        text = value.strip()
        if required and not text:
            raise self.error(f"{key!r} is empty")
        return text

    def choice(self, key: str, options: tuple[_Choice, ...]) -> _Choice:
        value = self.text(key)
        if value not in options:
            raise self.error(f"{key!r} is {value!r}", hint=f"one of {', '.join(options)}")
        return options[options.index(value)]  # typed as the option, not as str

    def items(self, key: str) -> list[Any]:
        value = self.data.get(key, [])
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.error(f"{key!r} is not a list")
        return value

    def flag(self, key: str) -> bool | None:
        value = self.data.get(key)
        if value is not None and not isinstance(value, bool):
            raise self.error(f"{key!r} is not true or false")
        return value


_CLAUSE_KEYS = {
    "id",
    "title",
    "summary",
    "kind",
    "form",
    "actor",
    "verification",
    "fulfilled_by",
    "alternative",
    "customer_specifies",
}


def _clause(entry: _Entry, section: Section, metric_names: tuple[str, ...]) -> Clause:
    entry.only(_CLAUSE_KEYS)
    clause_id = entry.text("id")
    entry.what = f"clause {clause_id}"
    try:
        own_section = section_of(clause_id)
    except CatalogueError as error:
        raise entry.error(error.message, error.hint) from None
    if own_section != section.number:
        raise entry.error(f"listed under section {section.number}, but its id names {own_section}")
    actor = entry.choice("actor", ACTORS)
    form = entry.choice("form", FORMS)
    methods = []
    for method in entry.items("verification"):
        if method not in METHODS:
            raise entry.error(
                f"verification method {method!r}", hint=f"one of {', '.join(METHODS)}"
            )
        methods.append(method)
    references: list[Reference] = []
    for text in entry.items("fulfilled_by"):
        try:
            references.append(parse_reference(str(text)))
        except CatalogueError as error:
            raise entry.error(error.message, error.hint) from None
        reference = references[-1]
        if reference.kind != "field" and not any(map(reference.matches_metric, metric_names)):
            raise entry.error(
                f"{reference} names no metric of ecssgyro.standard.metrics",
                hint="use a metric name of METRICS exactly",
            )
    alternative = bool(entry.flag("alternative"))
    if alternative and parent_of(clause_id) is None:
        raise entry.error("only a numbered item can be an alternative of its parent")
    obliged = actor == "customer" and form == "shall" and not alternative
    customer_specifies = entry.flag("customer_specifies")
    if customer_specifies is None:
        customer_specifies = obliged
    if obliged and not customer_specifies:
        raise entry.error(
            "a customer clause in the shall form is always for the spec to give",
            hint="mark a numbered option of an 'or' list as alternative: true",
        )
    if (actor == "customer" or customer_specifies) and not references:
        raise entry.error(
            "the customer has to specify something here, but fulfilled_by is empty",
            hint="add the field:, metric: or each: references that cover it",
        )
    return Clause(
        id=clause_id,
        section=section.number,
        heading=section.heading,
        title=entry.text("title"),
        summary=entry.text("summary", required=False),
        kind=entry.choice("kind", KINDS),
        form=form,
        actor=actor,
        verification=tuple(methods),
        fulfilled_by=tuple(references),
        alternative=alternative,
        customer_specifies=customer_specifies,
    )


def _metric_names() -> tuple[str, ...]:
    # Imported here: ecssgyro.spec may one day import this package, never the other way round
    # at import time.
    from ecssgyro.standard.metrics import METRICS

    return tuple(metric.name for metric in METRICS)


def load_catalogue(text: str, source: str = CATALOGUE_FILE) -> Catalogue:
    """Build a `Catalogue` from YAML text; raises `CatalogueError` on any defect."""
    top = _Entry(source, _read(source, text), "catalogue", 1)
    top.only({"standard", "sections"})
    standard = _Entry(source, top.data.get("standard"), "standard", 1)
    standard.only({"id", "title", "date"})
    sections: list[Section] = []
    clauses: list[Clause] = []
    seen: set[str] = set()
    metric_names = _metric_names()
    for raw in top.items("sections"):
        entry = _Entry(source, raw, "section", top.line)
        entry.only({"section", "heading", "clauses"})
        section = Section(entry.text("section"), entry.text("heading"))
        entry.what = f"section {section.number}"
        if any(s.number == section.number for s in sections):
            raise entry.error("listed twice")
        sections.append(section)
        for raw_clause in entry.items("clauses"):
            clause_entry = _Entry(source, raw_clause, "clause", entry.line)
            clause = _clause(clause_entry, section, metric_names)
            if clause.id in seen:
                raise clause_entry.error("listed twice")
            if clause.parent is not None and clause.parent not in seen:
                raise clause_entry.error(f"comes before its parent {clause.parent}")
            seen.add(clause.id)
            clauses.append(clause)
    if not clauses:
        raise top.error("no clauses")
    return Catalogue(
        standard=standard.text("id"),
        title=standard.text("title"),
        date=standard.text("date"),
        clauses=tuple(clauses),
        sections=tuple(sections),
    )


def load_glossary(text: str, source: str = GLOSSARY_FILE) -> Glossary:
    """Build a `Glossary` from YAML text; raises `CatalogueError` on any defect."""
    top = _Entry(source, _read(source, text), "glossary", 1)
    top.only({"terms", "abbreviations"})
    terms = []
    for raw in top.items("terms"):
        entry = _Entry(source, raw, "term", top.line)
        entry.only({"id", "term", "abbreviation", "definition"})
        terms.append(
            Term(
                id=entry.text("id"),
                term=entry.text("term"),
                definition=entry.text("definition"),
                abbreviation=entry.text("abbreviation", required=False) or None,
            )
        )
    abbreviations = []
    for raw in top.items("abbreviations"):
        entry = _Entry(source, raw, "abbreviation", top.line)
        entry.only({"abbreviation", "meaning"})
        abbreviations.append(Abbreviation(entry.text("abbreviation"), entry.text("meaning")))
    ids = [term.id for term in terms]
    if len(set(ids)) != len(ids):
        raise top.error("a term id is listed twice")
    return Glossary(tuple(terms), tuple(abbreviations))


def _packaged(name: str) -> str:
    return importlib.resources.files("ecssgyro.standard").joinpath(name).read_text("utf-8")


@functools.cache
def catalogue() -> Catalogue:
    """The clause catalogue of ECSS-E-ST-60-21C packaged with ecssgyro (read once)."""
    return load_catalogue(_packaged(CATALOGUE_FILE))


@functools.cache
def glossary() -> Glossary:
    """The clause 3.2 terms and 3.3 abbreviations packaged with ecssgyro (read once)."""
    return load_glossary(_packaged(GLOSSARY_FILE))
