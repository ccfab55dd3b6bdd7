"""The deviation register: requests for deviation (RFD, asked before the fact) and for waiver
(RFW, asked after a non-conformance), each with what it asks and how the customer decided.

A request names the requirements and clauses it departs from, the value or text it asks the
customer to accept and why. Its status is proposed until the customer decides; a decision
says who and when. Only an accepted waiver changes a verdict in the roll-up
(verify/procurement.py); a rejected or proposed request changes nothing, and an accepted
deviation is a change of the requirement, to carry into the next issue of the spec.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal, Self

from pydantic import BaseModel, ConfigDict, Field, model_validator

from ecssgyro.core.yaml import YamlDocument, load_model_with_source

#: A calendar date as the documents write it.
DATE_PATTERN = r"^\d{4}-(0[1-9]|1[0-2])-(0[1-9]|[12]\d|3[01])$"

RequestKind = Literal["deviation", "waiver"]
RequestStatus = Literal["proposed", "accepted", "rejected"]

#: The id prefix of each kind of request.
PREFIXES: dict[str, RequestKind] = {"RFD": "deviation", "RFW": "waiver"}

SCHEMA = "deviations.schema.json"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class SpecReference(_Strict):
    """The issue of the procurement spec a document answers."""

    id: str = Field(description="Document id of the spec (its document.id).")
    issue: str = Field(description="Issue of the spec answered (its document.issue).")


class Request(_Strict):
    """One request for deviation or waiver and the customer's decision on it."""

    id: str = Field(
        pattern=r"^RF[DW]-\d{3,}$",
        description="RFD-nnn for a deviation (before the fact), RFW-nnn for a waiver (after).",
    )
    title: str | None = Field(None, description="A few words on the departure.")
    requirements: list[str] = Field(
        default_factory=list, description="Ids of the spec's requirements it departs from."
    )
    clauses: list[str] = Field(
        default_factory=list, description="Clauses of the standard it departs from."
    )
    requested: str = Field(
        min_length=1,
        description="The value (with its unit, e.g. '3.5 arcsec') or text asked to be accepted.",
    )
    justification: str = Field(min_length=1, description="Why the departure is acceptable.")
    status: RequestStatus = Field(description="proposed, accepted or rejected.")
    decided_by: str | None = Field(
        None, description="Who decided for the customer (required once accepted or rejected)."
    )
    decided_on: str | None = Field(
        None, pattern=DATE_PATTERN, description="Date of the decision, YYYY-MM-DD."
    )

    @property
    def kind(self) -> RequestKind:
        return PREFIXES[self.id[:3]]

    @model_validator(mode="after")
    def _decided_when_closed(self) -> Self:
        if not self.requirements and not self.clauses:
            raise ValueError(
                f"{self.id} names no requirement and no clause (hint: list what it departs "
                "from under requirements or clauses)"
            )
        decided = self.decided_by is not None and self.decided_on is not None
        if self.status != "proposed" and not decided:
            raise ValueError(
                f"{self.id} is {self.status} but does not say who decided and when (hint: "
                "give decided_by and decided_on)"
            )
        if self.status == "proposed" and (self.decided_by or self.decided_on):
            raise ValueError(
                f"{self.id} is proposed but carries a decision (hint: set status to accepted "
                "or rejected, or remove decided_by and decided_on)"
            )
        return self


class RegisterHeader(_Strict):
    """Which register this is and which spec issue it departs from."""

    id: str = Field(description="Register id.")
    issue: str = Field(description="Issue of the register.")
    spec: SpecReference = Field(description="The spec the requests depart from.")


class DeviationRegister(_Strict):
    """Every request for deviation and waiver of one procurement."""

    document: RegisterHeader = Field(description="Register identification.")
    requests: list[Request] = Field(min_length=1, description="The requests, RFD and RFW.")

    @model_validator(mode="after")
    def _unique_ids(self) -> Self:
        seen: set[str] = set()
        for request in self.requests:
            if request.id in seen:
                raise ValueError(
                    f"request {request.id} is listed twice (hint: give each request its own id)"
                )
            seen.add(request.id)
        return self

    def request(self, request_id: str) -> Request | None:
        return next((r for r in self.requests if r.id == request_id), None)


@dataclass(frozen=True)
class LoadedRegister:
    """A deviation register with where it was read, for findings at its lines."""

    register: DeviationRegister
    path: Path
    document: YamlDocument


def load_register(path: Path | str) -> LoadedRegister:
    """Read a deviation register; a bad file is one SpecError at its line."""
    register, document = load_model_with_source(
        path, DeviationRegister, "a deviation register", SCHEMA
    )
    return LoadedRegister(register, Path(path), document)
