"""The standard as data: clauses, sections, glossary terms and the references that fulfil them.

Everything here is frozen: the catalogue is read once (see `loader`) and shared by the
checker, the verification engine and the reports. Clause ids follow the numbering of
ECSS-E-ST-60-21C exactly (`4.2.1d.3`, `5.4.2.2.2a`, `5.3a.1(a)`, `A.2.1<4>b.1`).
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from fnmatch import fnmatchcase
from types import MappingProxyType
from typing import Literal, get_args

from ecssgyro.core.errors import EcssGyroError

Kind = Literal["functional", "performance", "verification", "general", "DRD"]
Form = Literal["shall", "should", "may"]
Actor = Literal["customer", "supplier", "unit", "both"]
Method = Literal["test", "analysis", "review-of-design", "inspection"]
ReferenceKind = Literal["field", "metric", "each"]

KINDS: tuple[Kind, ...] = get_args(Kind)
FORMS: tuple[Form, ...] = get_args(Form)
ACTORS: tuple[Actor, ...] = get_args(Actor)
METHODS: tuple[Method, ...] = get_args(Method)

#: A clause id: section number, letter, then an optional numbered item and (a)-style sub-item.
CLAUSE_ID = re.compile(
    r"^(?P<section>\d+(?:\.\d+)*|A\.2\.1<\d>)(?P<letter>[a-z])"
    r"(?:\.(?P<item>\d{1,2})(?:\((?P<subitem>[a-z])\))?)?$"
)

_PATH_SEGMENT = r"(?:[a-z_][a-z0-9_]*|\*)"
_FIELD = re.compile(rf"^{_PATH_SEGMENT}(?:\.{_PATH_SEGMENT})*$")
_METRIC_GLOB = re.compile(r"^[a-z0-9*][a-z0-9.*\-]*$")
_ATTRIBUTE = re.compile(r"^[a-z_][a-z0-9_]*$")


class CatalogueError(EcssGyroError):
    """The packaged catalogue or glossary is malformed (a defect of ecssgyro, not of user input)."""


@dataclass(frozen=True)
class Reference:
    """One way a spec can cover a clause, in the language of docs/spec-vocabulary.md.

    ``field:<path>`` names a spec field, ``metric:<glob>`` a requirement metric and
    ``each:<glob>:<attribute>`` an attribute every matching requirement carries.
    """

    kind: ReferenceKind
    target: str
    attribute: str | None = None

    def __str__(self) -> str:
        if self.kind == "each":
            return f"each:{self.target}:{self.attribute}"
        return f"{self.kind}:{self.target}"

    @property
    def path(self) -> tuple[str, ...]:
        """The segments of a field path (``outputs.*.kind`` -> ``("outputs", "*", "kind")``)."""
        if self.kind != "field":
            raise ValueError(f"{self} is not a field reference")
        return tuple(self.target.split("."))

    @property
    def metric_glob(self) -> str | None:
        """The metric pattern of a metric or each reference; None for a field."""
        return None if self.kind == "field" else self.target

    def matches_metric(self, metric_name: str) -> bool:
        """Whether a requirement metric falls under this reference's glob."""
        glob = self.metric_glob
        return glob is not None and fnmatchcase(metric_name, glob)


def parse_reference(text: str) -> Reference:
    """Parse ``field:a.b``, ``metric:bias.*`` or ``each:noise.*:confidence_level``."""
    kind, _, rest = text.partition(":")
    if kind == "field" and _FIELD.match(rest):
        return Reference("field", rest)
    if kind == "metric" and _METRIC_GLOB.match(rest):
        return Reference("metric", rest)
    if kind == "each":
        glob, _, attribute = rest.rpartition(":")
        if _METRIC_GLOB.match(glob) and _ATTRIBUTE.match(attribute):
            return Reference("each", glob, attribute)
    raise CatalogueError(
        f"malformed reference {text!r}",
        hint="write field:<path>, metric:<glob> or each:<glob>:<attribute>",
    )


def section_of(clause_id: str) -> str:
    """The section of a clause id: ``5.4.2.2.2a`` -> ``5.4.2.2.2``, ``5.5f.12`` -> ``5.5``."""
    match = CLAUSE_ID.match(clause_id)
    if match is None:
        raise CatalogueError(
            f"malformed clause id {clause_id!r}",
            hint="ids look like 4.2.1d, 4.2.1d.3, 5.3a.1(a) or A.2.1<4>b.1",
        )
    return match["section"]


def parent_of(clause_id: str) -> str | None:
    """The clause a numbered item belongs to (``5.3a.1(a)`` -> ``5.3a.1`` -> ``5.3a``)."""
    if clause_id.endswith(")"):
        return clause_id[: clause_id.rindex("(")]
    match = CLAUSE_ID.match(clause_id)
    if match is None or match["item"] is None:
        return None
    return f"{match['section']}{match['letter']}"


@dataclass(frozen=True)
class Section:
    """A numbered section of the standard and its heading (a fact, copied as is)."""

    number: str
    heading: str

    @property
    def chapter(self) -> str:
        return self.number.split(".", 1)[0]


@dataclass(frozen=True)
class Clause:
    """One requirement of the standard, described in our own words."""

    id: str
    section: str
    heading: str
    title: str
    summary: str
    kind: Kind
    form: Form
    actor: Actor
    verification: tuple[Method, ...] = ()
    fulfilled_by: tuple[Reference, ...] = ()
    #: One option of an "either ... or" list; the parent clause carries the obligation.
    alternative: bool = False
    #: The spec has to give something for this clause, else it is "to be specified".
    customer_specifies: bool = False

    @property
    def chapter(self) -> str:
        """``4``, ``5`` or ``A``."""
        return self.section.split(".", 1)[0]

    @property
    def parent(self) -> str | None:
        return parent_of(self.id)

    def text(self) -> str:
        """Everything a search looks at, lower case."""
        parts = [
            self.id,
            self.section,
            self.heading,
            self.title,
            self.summary,
            self.kind,
            self.form,
            self.actor,
            *self.verification,
            *map(str, self.fulfilled_by),
        ]
        return "\n".join(parts).lower()


@dataclass(frozen=True)
class Catalogue:
    """All clauses in the standard's order, with lookups by id and by section."""

    standard: str
    title: str
    date: str
    clauses: tuple[Clause, ...]
    sections: tuple[Section, ...]
    _by_id: Mapping[str, Clause] = field(init=False, repr=False, compare=False)
    _headings: Mapping[str, str] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_by_id", MappingProxyType({c.id: c for c in self.clauses}))
        object.__setattr__(
            self, "_headings", MappingProxyType({s.number: s.heading for s in self.sections})
        )

    def __len__(self) -> int:
        return len(self.clauses)

    def __iter__(self) -> Iterator[Clause]:
        return iter(self.clauses)

    def __contains__(self, clause_id: object) -> bool:
        return clause_id in self._by_id

    def __getitem__(self, clause_id: str) -> Clause:
        try:
            return self._by_id[clause_id]
        except KeyError:
            raise KeyError(f"no clause {clause_id!r} in {self.standard}") from None

    def get(self, clause_id: str) -> Clause | None:
        return self._by_id.get(clause_id)

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(self._by_id)

    def heading(self, section: str) -> str:
        """The heading of a section number (``5.4.2.2.3`` -> ``Bias repeatability``)."""
        try:
            return self._headings[section]
        except KeyError:
            raise KeyError(f"no section {section!r} in the catalogue") from None

    def in_section(self, section: str) -> tuple[Clause, ...]:
        """Clauses of a section and of its subsections (``5.4.2`` gives all of bias)."""
        return tuple(
            c for c in self.clauses if c.section == section or c.section.startswith(section + ".")
        )

    def items_of(self, clause_id: str) -> tuple[Clause, ...]:
        """The numbered items of a clause (``4.2.1d`` -> ``4.2.1d.1`` to ``4.2.1d.4``)."""
        return tuple(c for c in self.clauses if c.parent == clause_id)

    def grep(self, text: str) -> tuple[Clause, ...]:
        """Clauses whose id, heading, title, summary, attributes or references contain `text`."""
        needle = text.lower()
        return tuple(c for c in self.clauses if needle in c.text())

    def customer_clauses(self) -> tuple[Clause, ...]:
        """The clauses a spec has to cover (or tailor out): the checker's completeness list."""
        return tuple(c for c in self.clauses if c.customer_specifies)


@dataclass(frozen=True)
class Term:
    """A term of clause 3.2, defined in our own words."""

    id: str
    term: str
    definition: str
    abbreviation: str | None = None


@dataclass(frozen=True)
class Abbreviation:
    """An abbreviated term of clause 3.3."""

    abbreviation: str
    meaning: str


@dataclass(frozen=True)
class Glossary:
    """The terms of 3.2 and the abbreviations of 3.3."""

    terms: tuple[Term, ...]
    abbreviations: tuple[Abbreviation, ...]

    def lookup(self, name: str) -> Term | Abbreviation | None:
        """A term by id, name or abbreviation, else an abbreviation; case-insensitive."""
        key = name.strip().lower()
        for term in self.terms:
            if key in {term.id, term.term.lower(), (term.abbreviation or "").lower()}:
                return term
        for abbreviation in self.abbreviations:
            if key == abbreviation.abbreviation.lower():
                return abbreviation
        return None
