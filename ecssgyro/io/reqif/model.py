"""What an ecssgyro ReqIF file holds: its types, attribute names and stable identifiers.

DOORS and Polarion map four standard attributes on import (ReqIF.ForeignID, ReqIF.Name,
ReqIF.Text, ReqIF.ChapterName); ReqIF.Text is XHTML, as those tools write it, so a ``≤``
or ``√`` arrives as itself. The ECSS.* attributes carry what a requirement needs to come
back into a spec (clause, metric, limit, conditions, verification, the other parameters as
JSON); verification method, performance type and verdict are enumerations a requirements
tool can filter on. The clauses requirements trace to are objects of their own, with a
SPEC-RELATION from each requirement to its clause.
Identifiers are UUID5 of the document id and the requirement id, so exporting the same spec
twice gives the same identifiers and a requirements tool updates objects instead of
duplicating them.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass
from typing import get_args

from ecssgyro.spec.model import PerformanceType, VerificationMethod
from ecssgyro.verify.results import Verdict

#: The XML namespace of ReqIF 1.0 (OMG formal/2011-04-02).
REQIF_NAMESPACE = "http://www.omg.org/spec/ReqIF/20110401/reqif.xsd"
XHTML_NAMESPACE = "http://www.w3.org/1999/xhtml"
REQIF_VERSION = "1.0"

#: Fixed namespace of every identifier ecssgyro writes (never change it: ids would move).
_ID_NAMESPACE = uuid.UUID("6f1c2d4e-2b7a-5d0e-9c31-60d21c0e55a1")

FOREIGN_ID = "ReqIF.ForeignID"
NAME = "ReqIF.Name"
TEXT = "ReqIF.Text"
CHAPTER_NAME = "ReqIF.ChapterName"
CLAUSE = "ECSS.Clause"
METRIC = "ECSS.Metric"
LIMIT = "ECSS.Limit"
VERIFICATION = "ECSS.Verification"
PERFORMANCE_TYPE = "ECSS.PerformanceType"
CONFIDENCE_LEVEL = "ECSS.ConfidenceLevel"
INTERPRETATION = "ECSS.StatisticalInterpretation"
RATIONALE = "ECSS.Rationale"
PARAMETERS = "ECSS.Parameters"
CONDITIONS = "ECSS.Conditions"
VERDICT = "ECSS.Verdict"
DOCUMENT_ID = "ECSS.DocumentId"
ISSUE = "ECSS.Issue"
DATE = "ECSS.Date"
DOCUMENT = "ECSS.Document"
DEFAULTS = "ECSS.Defaults"
CONDITION_SETS = "ECSS.ConditionSets"

REQUIREMENT_TYPE = "Requirement"
HEADING_TYPE = "Heading"
CLAUSE_TYPE = "Clause"
SPECIFICATION_TYPE = "Specification"
#: The one relation: requirement (source) traces to clause (target). StrictDoc reads a
#: relation type named "Parent" as its plain parent link.
TRACES_TO_TYPE = "Parent"
CLAUSES_CHAPTER = "ECSS-E-ST-60-21C clauses traced"

#: Attributes of each object type, in the order they are written.
REQUIREMENT_ATTRIBUTES = (
    FOREIGN_ID,
    NAME,
    TEXT,
    CLAUSE,
    METRIC,
    LIMIT,
    VERIFICATION,
    PERFORMANCE_TYPE,
    CONFIDENCE_LEVEL,
    INTERPRETATION,
    RATIONALE,
    CONDITIONS,
    VERDICT,
    PARAMETERS,
)
HEADING_ATTRIBUTES = (FOREIGN_ID, CHAPTER_NAME)
CLAUSE_ATTRIBUTES = (FOREIGN_ID, NAME, TEXT)
SPECIFICATION_ATTRIBUTES = (DOCUMENT_ID, ISSUE, NAME, DATE, DOCUMENT, DEFAULTS, CONDITION_SETS)


@dataclass(frozen=True)
class AttributeKind:
    """How an attribute is typed in ReqIF: STRING, XHTML, DATE or ENUMERATION of a datatype."""

    tag: str
    datatype: str
    multi_valued: bool = False


STRING_KIND = AttributeKind("STRING", "String")
#: Attributes that are not plain strings; every other one is `STRING_KIND`.
ATTRIBUTE_KINDS: dict[str, AttributeKind] = {
    TEXT: AttributeKind("XHTML", "XHTML"),
    DATE: AttributeKind("DATE", "Date"),
    VERIFICATION: AttributeKind("ENUMERATION", "VerificationMethod", multi_valued=True),
    PERFORMANCE_TYPE: AttributeKind("ENUMERATION", "PerformanceType"),
    VERDICT: AttributeKind("ENUMERATION", "Verdict"),
}

#: The values of each enumeration datatype (a performance type may still be TBS).
ENUMERATIONS: dict[str, tuple[str, ...]] = {
    "VerificationMethod": get_args(VerificationMethod),
    "PerformanceType": (*get_args(PerformanceType), "TBS"),
    "Verdict": get_args(Verdict),
}

#: Chapters of the export, one per metric family, named after the clauses they cover.
CHAPTERS: dict[str, str] = {
    "bias": "Bias (5.4.2)",
    "noise": "Noise (5.4.3)",
    "scale-factor": "Scale factor (5.4.4)",
    "misalignment": "Misalignment (5.4.5)",
    "datation": "Datation, synchronisation and latency (5.4.6)",
    "synchronisation": "Datation, synchronisation and latency (5.4.6)",
    "latency": "Datation, synchronisation and latency (5.4.6)",
    "start-up": "Start-up and warm-up (4.3, 4.4, 5.4.7, 5.4.8)",
    "warm-up": "Start-up and warm-up (4.3, 4.4, 5.4.7, 5.4.8)",
    "output": "Bandwidth and quantisation (5.4.9, 5.4.11)",
    "anti-aliasing": "Anti-aliasing (5.4.10)",
    "failure-detection": "Failure detection (5.4.12)",
    "stimulation": "Stimulation (5.4.13)",
    "statement": "Other requirements",
}


def identifier(*parts: str) -> str:
    """A stable XML ID: '_' and the UUID5 of the parts (an XML ID may not start with a digit)."""
    return "_" + str(uuid.uuid5(_ID_NAMESPACE, "\x1f".join(parts)))
