"""Export a spec's requirements as ReqIF 1.0 for DOORS or Polarion.

The XML is written with the standard library's ElementTree, which escapes every text and
attribute value (``<``, ``&``, quotes, newlines). The `reqif` package's unparser is a
pass-through writer that leaves LONG-NAME and DESC as given, so spec text with a quote or a
``<`` would break the file; `reqif` reads the result back (`io.reqif.importer`) and its bundled OMG
schema validates it (tests/unit/test_reqif.py).
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from ecssgyro import __version__
from ecssgyro.core.quantities import TBS, is_given
from ecssgyro.io.reqif import model as names
from ecssgyro.io.reqif.model import REQIF_NAMESPACE, identifier
from ecssgyro.report.texts import conditions_text, specified_text
from ecssgyro.spec.model import Requirement, Spec, WithText

#: Requirement fields that have an attribute of their own; the rest go to ECSS.Parameters.
_OWN_ATTRIBUTES = {
    "id",
    "metric",
    "clause",
    "title",
    "limit",
    "verification",
    "performance_type",
    "confidence_level",
    "statistical_interpretation",
    "conditions",
    "rationale",
}


@dataclass(frozen=True)
class ObjectRecord:
    """One SPEC-OBJECT to write: its identifier, type and attribute values by name."""

    identifier: str
    type_name: str
    long_name: str
    values: dict[str, str]


def _q(tag: str) -> str:
    return f"{{{REQIF_NAMESPACE}}}{tag}"


def _sub(parent: ET.Element, tag: str, text: str | None = None, **attributes: str) -> ET.Element:
    element = ET.SubElement(
        parent, _q(tag), {k.replace("_", "-"): v for k, v in attributes.items()}
    )
    if text is not None:
        element.text = text
    return element


def last_change(spec: Spec) -> str:
    """The document date as an xsd:dateTime: the same spec issue always exports the same file."""
    date = spec.document.date or "1970-01-01"
    return f"{date[:10]}T00:00:00Z"


def requirement_text(spec: Spec, requirement: Requirement) -> str:
    """The requirement as one readable line for ReqIF.Text."""
    statement = requirement.text if isinstance(requirement, WithText) else None
    if requirement.limit is None and statement:
        return str(statement)
    text = f"{requirement.metric_info.title}: {specified_text(spec, requirement)}"
    conditions = conditions_text(requirement)
    return f"{text}; {conditions}" if conditions else text


def _cell(value: object) -> str:
    """A default-filled statistics value as ReqIF attribute text."""
    if value == TBS:
        return TBS  # still to be specified: the importer writes it back as TBS
    if not is_given(value):
        return ""
    if isinstance(value, list):
        return ", ".join(value)
    if isinstance(value, float):  # the confidence level, a fraction
        return f"{100 * value:g} %"
    return str(value)


def parameters_json(requirement: Requirement) -> str:
    """Every other field of the requirement, as written, in a JSON object."""
    dumped: dict[str, Any] = requirement.model_dump(mode="json", by_alias=True, exclude_none=True)
    rest = {key: value for key, value in dumped.items() if key not in _OWN_ATTRIBUTES}
    return json.dumps(rest, ensure_ascii=False, sort_keys=True)


def requirement_record(spec: Spec, requirement: Requirement) -> ObjectRecord:
    effective = spec.effective(requirement)
    values = {
        names.FOREIGN_ID: requirement.id,
        names.NAME: requirement.title or requirement.metric_info.title,
        names.TEXT: requirement_text(spec, requirement),
        names.CLAUSE: requirement.traced_clause,
        names.METRIC: requirement.metric,
        names.LIMIT: requirement.limit.text
        if hasattr(requirement.limit, "text")
        else str(requirement.limit or ""),
        names.VERIFICATION: _cell(effective.verification),
        names.PERFORMANCE_TYPE: _cell(effective.performance_type),
        names.CONFIDENCE_LEVEL: _cell(effective.confidence_level),
        names.INTERPRETATION: _cell(effective.statistical_interpretation),
        names.RATIONALE: requirement.rationale or "",
        names.PARAMETERS: parameters_json(requirement),
    }
    return ObjectRecord(
        identifier=identifier(spec.document.id, "requirement", requirement.id),
        type_name=names.REQUIREMENT_TYPE,
        long_name=requirement.id,
        values={key: value for key, value in values.items() if value != ""},
    )


def chapters(spec: Spec) -> list[tuple[ObjectRecord, list[ObjectRecord]]]:
    """Heading objects, one per metric family in the order the spec first uses it."""
    grouped: dict[str, list[ObjectRecord]] = {}
    for requirement in spec.requirements:
        chapter = names.CHAPTERS.get(requirement.metric_info.family, "Other requirements")
        grouped.setdefault(chapter, []).append(requirement_record(spec, requirement))
    result = []
    for number, (chapter, records) in enumerate(grouped.items(), start=1):
        heading = ObjectRecord(
            identifier=identifier(spec.document.id, "heading", chapter),
            type_name=names.HEADING_TYPE,
            long_name=chapter,
            values={names.FOREIGN_ID: f"{spec.document.id}-H{number}", names.CHAPTER_NAME: chapter},
        )
        result.append((heading, records))
    return result


def attribute_id(attribute: str, owner: str = "") -> str:
    return identifier("ecssgyro", "attribute", owner, attribute)


def type_id(type_name: str) -> str:
    return identifier("ecssgyro", "type", type_name)


def _spec_type(
    parent: ET.Element, tag: str, type_name: str, attributes: Iterable[str], changed: str
) -> None:
    element = _sub(
        parent,
        tag,
        IDENTIFIER=type_id(type_name),
        LAST_CHANGE=changed,
        LONG_NAME=type_name,
    )
    definitions = _sub(element, "SPEC-ATTRIBUTES")
    for attribute in attributes:
        definition = _sub(
            definitions,
            "ATTRIBUTE-DEFINITION-STRING",
            IDENTIFIER=attribute_id(attribute, type_name),
            LAST_CHANGE=changed,
            LONG_NAME=attribute,
        )
        _sub(_sub(definition, "TYPE"), "DATATYPE-DEFINITION-STRING-REF", type_id("String"))


def _values(parent: ET.Element, type_name: str, values: dict[str, str]) -> None:
    container = _sub(parent, "VALUES")
    for name, value in values.items():
        attribute = _sub(container, "ATTRIBUTE-VALUE-STRING", THE_VALUE=value)
        _sub(
            _sub(attribute, "DEFINITION"),
            "ATTRIBUTE-DEFINITION-STRING-REF",
            attribute_id(name, type_name),
        )


def _object(parent: ET.Element, record: ObjectRecord, changed: str) -> None:
    element = _sub(
        parent,
        "SPEC-OBJECT",
        IDENTIFIER=record.identifier,
        LAST_CHANGE=changed,
        LONG_NAME=record.long_name,
    )
    _sub(_sub(element, "TYPE"), "SPEC-OBJECT-TYPE-REF", type_id(record.type_name))
    _values(element, record.type_name, record.values)


def _hierarchy(
    parent: ET.Element, document_id: str, record: ObjectRecord, changed: str
) -> ET.Element:
    element = _sub(
        parent,
        "SPEC-HIERARCHY",
        IDENTIFIER=identifier(document_id, "hierarchy", record.identifier),
        LAST_CHANGE=changed,
    )
    _sub(_sub(element, "OBJECT"), "SPEC-OBJECT-REF", record.identifier)
    return element


def export_reqif(spec: Spec) -> bytes:
    """The spec's requirements as a ReqIF 1.0 document (UTF-8 bytes)."""
    ET.register_namespace("", REQIF_NAMESPACE)
    ET.register_namespace("xhtml", names.XHTML_NAMESPACE)
    changed = last_change(spec)
    document = spec.document
    root = ET.Element(_q("REQ-IF"))
    header = _sub(
        _sub(root, "THE-HEADER"), "REQ-IF-HEADER", IDENTIFIER=identifier(document.id, "header")
    )
    _sub(header, "COMMENT", f"Requirements of {document.id} issue {document.issue}")
    _sub(header, "CREATION-TIME", changed)
    _sub(header, "REPOSITORY-ID", document.id)
    _sub(header, "REQ-IF-TOOL-ID", f"ecssgyro {__version__}")
    _sub(header, "REQ-IF-VERSION", names.REQIF_VERSION)
    _sub(header, "SOURCE-TOOL-ID", f"ecssgyro {__version__}")
    _sub(header, "TITLE", document.title or document.id)

    content = _sub(_sub(root, "CORE-CONTENT"), "REQ-IF-CONTENT")
    _sub(
        _sub(content, "DATATYPES"),
        "DATATYPE-DEFINITION-STRING",
        IDENTIFIER=type_id("String"),
        LAST_CHANGE=changed,
        LONG_NAME="String",
        MAX_LENGTH="32000",
    )
    types = _sub(content, "SPEC-TYPES")
    object_types = (
        (names.REQUIREMENT_TYPE, names.REQUIREMENT_ATTRIBUTES),
        (names.HEADING_TYPE, names.HEADING_ATTRIBUTES),
    )
    for type_name, attributes in object_types:
        _spec_type(types, "SPEC-OBJECT-TYPE", type_name, attributes, changed)
    _spec_type(
        types,
        "SPECIFICATION-TYPE",
        names.SPECIFICATION_TYPE,
        names.SPECIFICATION_ATTRIBUTES,
        changed,
    )

    groups = chapters(spec)
    objects = _sub(content, "SPEC-OBJECTS")
    for heading, records in groups:
        for record in (heading, *records):
            _object(objects, record, changed)

    specification = _sub(
        _sub(content, "SPECIFICATIONS"),
        "SPECIFICATION",
        IDENTIFIER=identifier(document.id, "specification"),
        LAST_CHANGE=changed,
        LONG_NAME=document.title or document.id,
    )
    _sub(_sub(specification, "TYPE"), "SPECIFICATION-TYPE-REF", type_id(names.SPECIFICATION_TYPE))
    _values(
        specification,
        names.SPECIFICATION_TYPE,
        {
            names.DOCUMENT_ID: document.id,
            names.ISSUE: document.issue,
            names.NAME: document.title or document.id,
        },
    )
    children = _sub(specification, "CHILDREN")
    for heading, records in groups:
        chapter = _hierarchy(children, document.id, heading, changed)
        if records:
            below = _sub(chapter, "CHILDREN")
            for record in records:
                _hierarchy(below, document.id, record, changed)
    ET.indent(root, space="  ")
    body: bytes = ET.tostring(root, encoding="utf-8", xml_declaration=False)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + body + b"\n"
