"""What an ecssgyro ReqIF file holds: its types, attribute names and stable identifiers.

DOORS and Polarion map four standard attributes on import (ReqIF.ForeignID, ReqIF.Name,
ReqIF.Text, ReqIF.ChapterName); the ECSS.* attributes carry what a requirement needs to come
back into a spec (clause, metric, limit, verification, the other parameters as JSON).
Identifiers are UUID5 of the document id and the requirement id, so exporting the same spec
twice gives the same identifiers and a requirements tool updates objects instead of
duplicating them.
"""

from __future__ import annotations

import uuid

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
DOCUMENT_ID = "ECSS.DocumentId"
ISSUE = "ECSS.Issue"

REQUIREMENT_TYPE = "Requirement"
HEADING_TYPE = "Heading"
SPECIFICATION_TYPE = "Specification"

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
    PARAMETERS,
)
HEADING_ATTRIBUTES = (FOREIGN_ID, CHAPTER_NAME)
SPECIFICATION_ATTRIBUTES = (DOCUMENT_ID, ISSUE, NAME)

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
