"""The supplier's statement of compliance (SoC): an answer to every requirement of a spec and
to every clause of the standard the supplier has to meet, with the documents that close them.

The answers are C, PC, NC or NA with a comment, and a reference to the request for deviation
or waiver that covers a departure; `open` marks an item not answered yet (`soc init` writes
every item open). The supplier's documents (analyses, reviews of design, inspections) name
what they close; the customer records an acceptance on each document it accepts. The SoC
names the deviation register its answers refer to, relative to its own folder.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal, Self

from pydantic import BaseModel, ConfigDict, Field, model_validator

from ecssgyro.core.errors import SpecError, excerpt
from ecssgyro.core.files import confined
from ecssgyro.core.yaml import YamlDocument, load_model_with_source
from ecssgyro.spec.deviations import DATE_PATTERN, SpecReference
from ecssgyro.spec.model import Spec
from ecssgyro.standard import Clause, catalogue

#: A supplier's answer; `open` while the item is not answered yet.
Answer = Literal["C", "PC", "NC", "NA", "open"]

#: Clause actors whose clauses the supplier answers: what the unit does, what the supplier
#: provides, and what both agree. The customer's clauses are answered by the spec itself.
SUPPLIER_ACTORS: frozenset[str] = frozenset({"supplier", "unit", "both"})

SCHEMA = "soc.schema.json"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Acceptance(_Strict):
    """The customer's acceptance of a supplier document."""

    by: str = Field(min_length=1, description="Who accepted it, for the customer.")
    date: str = Field(pattern=DATE_PATTERN, description="Date of the acceptance, YYYY-MM-DD.")


class StatementHeader(_Strict):
    """Which statement this is, whose, and what it answers."""

    id: str = Field(description="Document id of the statement of compliance.")
    issue: str = Field(description="Issue of the statement.")
    supplier: str = Field(description="The supplier who answers.")
    date: str | None = Field(None, pattern=DATE_PATTERN, description="Date, YYYY-MM-DD.")
    spec: SpecReference = Field(description="The spec issue answered.")
    deviations: str | None = Field(
        None,
        description="The deviation register the answers refer to, a file relative to this one.",
    )


class ItemAnswer(_Strict):
    """The answer to one requirement or clause."""

    id: str = Field(description="Requirement id of the spec, or clause id of the standard.")
    compliance: Answer = Field(description="C, PC, NC, NA, or open while not answered.")
    comment: str | None = Field(None, description="The supplier's comment or justification.")
    requests: list[str] = Field(
        default_factory=list,
        description="Requests for deviation or waiver (RFD-nnn, RFW-nnn) covering a departure.",
    )


class SupplierDocument(_Strict):
    """A supplier document that closes requirements or clauses, and its acceptance."""

    id: str = Field(description="Document reference.")
    issue: str = Field(description="Document issue.")
    title: str | None = Field(None, description="Document title.")
    method: Literal["analysis", "review-of-design", "inspection"] = Field(
        description="How the document verifies: analysis, review-of-design or inspection."
    )
    closes: list[str] = Field(
        min_length=1, description="Requirement ids and clause ids the document closes."
    )
    value: str | None = Field(
        None, description="A declared value with its unit, for a requirement with a limit."
    )
    verdict: Literal["compliant", "non-compliant"] | None = Field(
        None, description="The verdict the document declares, where it declares no value."
    )
    accepted: Acceptance | None = Field(
        None, description="The customer's acceptance; absent while the document awaits it."
    )


class StatementOfCompliance(_Strict):
    """A supplier's statement of compliance against one issue of a procurement spec."""

    document: StatementHeader = Field(description="Statement identification.")
    requirements: list[ItemAnswer] = Field(
        default_factory=list, description="One answer per requirement of the spec."
    )
    clauses: list[ItemAnswer] = Field(
        default_factory=list,
        description="One answer per applicable clause of the standard that the supplier meets.",
    )
    documents: list[SupplierDocument] = Field(
        default_factory=list, description="Supplier documents closing requirements or clauses."
    )

    @model_validator(mode="after")
    def _each_once(self) -> Self:
        for name, items in (("requirements", self.requirements), ("clauses", self.clauses)):
            seen: set[str] = set()
            for item in items:
                if item.id in seen:
                    raise ValueError(
                        f"{name}: {item.id} is answered twice (hint: keep one answer per item)"
                    )
                seen.add(item.id)
        return self

    def answer(self, item_id: str, *, clause: bool = False) -> ItemAnswer | None:
        """The answer to a requirement (or, with `clause`, to a clause of the standard)."""
        items = self.clauses if clause else self.requirements
        return next((item for item in items if item.id == item_id), None)

    def documents_closing(self, item_id: str) -> list[SupplierDocument]:
        return [document for document in self.documents if item_id in document.closes]


@dataclass(frozen=True)
class LoadedStatement:
    """A statement of compliance with where it was read."""

    statement: StatementOfCompliance
    path: Path
    document: YamlDocument

    def register_path(self) -> Path | None:
        """The deviation register the statement names, inside the statement's folder."""
        name = self.statement.document.deviations
        if name is None:
            return None
        path = confined(self.path.parent, name)
        if path is None:
            raise SpecError(
                f"document.deviations: {excerpt(name)} is outside the statement's folder",
                where=self.document.source.where(("document", "deviations")),
                hint="name the register relative to the statement, without '..'",
            )
        if not path.is_file():
            raise SpecError(
                f"document.deviations: the register {name} does not exist",
                where=self.document.source.where(("document", "deviations")),
                hint="write the register beside the statement, or correct the file name",
            )
        return path


def load_statement(path: Path | str) -> LoadedStatement:
    """Read a statement of compliance; a bad file is one SpecError at its line."""
    statement, document = load_model_with_source(
        path, StatementOfCompliance, "a statement of compliance", SCHEMA
    )
    return LoadedStatement(statement, Path(path), document)


@dataclass(frozen=True)
class Item:
    """Something a statement of compliance has to answer."""

    id: str
    title: str
    clause: str
    """The clause it traces to (its own id for a clause)."""


def requirement_items(spec: Spec) -> list[Item]:
    """Every requirement of the spec whose clause is not tailored out."""
    items = []
    for requirement in spec.requirements:
        clause = requirement.traced_clause
        tailoring = spec.tailoring_of(clause)
        if tailoring is not None and tailoring.status == "not-applicable":
            continue
        title = requirement.title or requirement.metric_info.title
        items.append(Item(requirement.id, title, clause))
    return items


def answers_clause(clause: Clause, spec: Spec) -> bool:
    """Whether a supplier answers the clause: the unit's, the supplier's and the joint
    clauses, applicable as tailored, except the options of an either-or list (their parent
    carries the obligation)."""
    if clause.actor not in SUPPLIER_ACTORS or clause.alternative:
        return False
    tailoring = spec.tailoring_of(clause.id)
    return tailoring is None or tailoring.status != "not-applicable"


def clause_items(spec: Spec) -> list[Item]:
    """Every clause of the standard the supplier answers, in the standard's order."""
    return [
        Item(clause.id, clause.title, clause.id)
        for clause in catalogue()
        if answers_clause(clause, spec)
    ]


def check_answers(loaded: LoadedStatement, spec: Spec) -> None:
    """Refuse a statement written against another spec (another document id): its answers
    would be laid over requirements they do not answer. Another issue of the same spec is
    the checker's warning, not a refusal."""
    answered = loaded.statement.document.spec
    if answered.id != spec.document.id:
        raise SpecError(
            f"the statement answers {answered.id}, not the spec {spec.document.id}",
            where=loaded.document.source.where(("document", "spec")),
            hint="give the statement of compliance written against this spec",
        )
