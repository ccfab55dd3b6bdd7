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
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from ecssgyro.core.dates import document_date as dated
from ecssgyro.core.quantities import TBS, is_given
from ecssgyro.core.version import __version__
from ecssgyro.io.reqif import model as names
from ecssgyro.io.reqif.model import REQIF_NAMESPACE, identifier
from ecssgyro.report.texts import conditions_text, specified_text
from ecssgyro.spec.model import Requirement, Spec, WithText
from ecssgyro.standard import catalogue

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

#: A value: text for STRING, XHTML and DATE attributes, the chosen words of an ENUMERATION.
Value = str | tuple[str, ...]


@dataclass(frozen=True)
class ObjectRecord:
    """One SPEC-OBJECT to write: its identifier, type and attribute values by name."""

    identifier: str
    type_name: str
    long_name: str
    values: dict[str, Value]


def _q(tag: str) -> str:
    return f"{{{REQIF_NAMESPACE}}}{tag}"


def _sub(parent: ET.Element, tag: str, text: str | None = None, **attributes: str) -> ET.Element:
    element = ET.SubElement(
        parent, _q(tag), {k.replace("_", "-"): v for k, v in attributes.items()}
    )
    if text is not None:
        element.text = text
    return element


def document_date(spec: Spec) -> str:
    """The date of the document: its own, else SOURCE_DATE_EPOCH, else today (UTC).

    A spec with a date always exports the same file; one without is dated when it is
    exported, never with a placeholder.
    """
    return dated(spec.document.date).isoformat()


def last_change(spec: Spec) -> str:
    """The document date as an xsd:dateTime, the LAST-CHANGE of every element."""
    return f"{document_date(spec)}T00:00:00Z"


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
    if isinstance(value, float):  # the confidence level, a fraction
        return f"{100 * value:g} %"
    return str(value)


def _json(data: Any) -> str:
    return json.dumps(data, ensure_ascii=False, sort_keys=True) if data else ""


def parameters_json(requirement: Requirement) -> str:
    """Every other field of the requirement, as written, in a JSON object."""
    dumped: dict[str, Any] = requirement.model_dump(mode="json", by_alias=True, exclude_none=True)
    rest = {key: value for key, value in dumped.items() if key not in _OWN_ATTRIBUTES}
    return json.dumps(rest, ensure_ascii=False, sort_keys=True)


def requirement_record(
    spec: Spec, requirement: Requirement, verdict: str | None = None
) -> ObjectRecord:
    effective = spec.effective(requirement)
    performance = _cell(effective.performance_type)
    values: dict[str, Value] = {
        names.FOREIGN_ID: requirement.id,
        names.NAME: requirement.title or requirement.metric_info.title,
        names.TEXT: requirement_text(spec, requirement),
        names.CLAUSE: requirement.traced_clause,
        names.METRIC: requirement.metric,
        names.LIMIT: requirement.limit.text
        if hasattr(requirement.limit, "text")
        else str(requirement.limit or ""),
        names.VERIFICATION: tuple(effective.verification or ()),
        names.PERFORMANCE_TYPE: (performance,) if performance else (),
        names.CONFIDENCE_LEVEL: _cell(effective.confidence_level),
        names.INTERPRETATION: _cell(effective.statistical_interpretation),
        names.RATIONALE: requirement.rationale or "",
        names.CONDITIONS: _cell(effective.conditions),
        names.VERDICT: (verdict,) if verdict else (),
        names.PARAMETERS: parameters_json(requirement),
    }
    return ObjectRecord(
        identifier=identifier(spec.document.id, "requirement", requirement.id),
        type_name=names.REQUIREMENT_TYPE,
        long_name=requirement.id,
        values={key: value for key, value in values.items() if value not in ("", ())},
    )


def _heading(spec: Spec, number: int, chapter: str) -> ObjectRecord:
    return ObjectRecord(
        identifier=identifier(spec.document.id, "heading", chapter),
        type_name=names.HEADING_TYPE,
        long_name=chapter,
        values={names.FOREIGN_ID: f"{spec.document.id}-H{number}", names.CHAPTER_NAME: chapter},
    )


def chapters(
    spec: Spec, verdicts: Mapping[str, str] | None = None
) -> list[tuple[ObjectRecord, list[ObjectRecord]]]:
    """Heading objects, one per metric family in the order the spec first uses it."""
    grouped: dict[str, list[ObjectRecord]] = {}
    for requirement in spec.requirements:
        chapter = names.CHAPTERS.get(requirement.metric_info.family, "Other requirements")
        verdict = (verdicts or {}).get(requirement.id)
        grouped.setdefault(chapter, []).append(requirement_record(spec, requirement, verdict))
    return [
        (_heading(spec, number, chapter), records)
        for number, (chapter, records) in enumerate(grouped.items(), start=1)
    ]


def clause_records(spec: Spec) -> list[ObjectRecord]:
    """One object per clause the requirements trace to, in the order of first use."""
    records: dict[str, ObjectRecord] = {}
    for requirement in spec.requirements:
        clause_id = requirement.traced_clause
        if clause_id in records:
            continue
        clause = catalogue().get(clause_id)
        values: dict[str, Value] = {
            names.FOREIGN_ID: clause_id,
            names.NAME: clause.title if clause else clause_id,
        }
        if clause is not None and clause.summary:
            values[names.TEXT] = clause.summary
        records[clause_id] = ObjectRecord(
            identifier=identifier(spec.document.id, "clause", clause_id),
            type_name=names.CLAUSE_TYPE,
            long_name=clause_id,
            values=values,
        )
    return list(records.values())


def specification_values(spec: Spec) -> dict[str, Value]:
    """The document, its defaults and its condition sets: what requirements refer to."""
    document = spec.document
    rest = document.model_dump(
        mode="json", exclude_none=True, exclude={"id", "issue", "title", "date"}
    )
    values: dict[str, Value] = {
        names.DOCUMENT_ID: document.id,
        names.ISSUE: document.issue,
        names.NAME: document.title or document.id,
        names.DATE: f"{document.date[:10]}T00:00:00Z" if document.date else "",
        names.DOCUMENT: _json(rest),
        names.DEFAULTS: _json(spec.defaults.model_dump(mode="json", exclude_none=True)),
        names.CONDITION_SETS: _json(
            {
                name: conditions.model_dump(mode="json", by_alias=True, exclude_none=True)
                for name, conditions in (spec.conditions or {}).items()
            }
        ),
    }
    return {key: value for key, value in values.items() if value != ""}


def attribute_id(attribute: str, owner: str = "") -> str:
    return identifier("ecssgyro", "attribute", owner, attribute)


def type_id(type_name: str) -> str:
    return identifier("ecssgyro", "type", type_name)


def enum_value_id(datatype: str, word: str) -> str:
    return identifier("ecssgyro", "enum-value", datatype, word)


def _datatypes(parent: ET.Element, changed: str) -> None:
    datatypes = _sub(parent, "DATATYPES")
    common = {"LAST_CHANGE": changed}
    _sub(
        datatypes,
        "DATATYPE-DEFINITION-STRING",
        IDENTIFIER=type_id("String"),
        LONG_NAME="String",
        MAX_LENGTH="32000",
        **common,
    )
    for tag, name in (("XHTML", "XHTML"), ("DATE", "Date")):
        _sub(
            datatypes,
            f"DATATYPE-DEFINITION-{tag}",
            IDENTIFIER=type_id(name),
            LONG_NAME=name,
            **common,
        )
    for name, words in names.ENUMERATIONS.items():
        enumeration = _sub(
            datatypes,
            "DATATYPE-DEFINITION-ENUMERATION",
            IDENTIFIER=type_id(name),
            LONG_NAME=name,
            **common,
        )
        values = _sub(enumeration, "SPECIFIED-VALUES")
        for key, word in enumerate(words):
            value = _sub(
                values, "ENUM-VALUE", IDENTIFIER=enum_value_id(name, word), LONG_NAME=word, **common
            )
            _sub(_sub(value, "PROPERTIES"), "EMBEDDED-VALUE", KEY=str(key), OTHER_CONTENT=word)


def _kind(attribute: str) -> names.AttributeKind:
    return names.ATTRIBUTE_KINDS.get(attribute, names.STRING_KIND)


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
        kind = _kind(attribute)
        extra = {"MULTI_VALUED": "true" if kind.multi_valued else "false"}
        definition = _sub(
            definitions,
            f"ATTRIBUTE-DEFINITION-{kind.tag}",
            IDENTIFIER=attribute_id(attribute, type_name),
            LAST_CHANGE=changed,
            LONG_NAME=attribute,
            **(extra if kind.tag == "ENUMERATION" else {}),
        )
        _sub(
            _sub(definition, "TYPE"), f"DATATYPE-DEFINITION-{kind.tag}-REF", type_id(kind.datatype)
        )


def _xhtml(parent: ET.Element, text: str) -> None:
    """Text as an XHTML div, a line break for each new line (ET escapes the text)."""
    div = ET.SubElement(parent, f"{{{names.XHTML_NAMESPACE}}}div")
    lines = text.split("\n")
    div.text = lines[0]
    for line in lines[1:]:
        ET.SubElement(div, f"{{{names.XHTML_NAMESPACE}}}br").tail = line


def _values(parent: ET.Element, type_name: str, values: dict[str, Value]) -> None:
    container = _sub(parent, "VALUES")
    for name, value in values.items():
        kind = _kind(name)
        if kind.tag == "ENUMERATION":
            attribute = _sub(container, "ATTRIBUTE-VALUE-ENUMERATION")
            chosen = _sub(attribute, "VALUES")
            for word in value if isinstance(value, tuple) else (value,):
                _sub(chosen, "ENUM-VALUE-REF", enum_value_id(kind.datatype, word))
        elif kind.tag == "XHTML":
            attribute = _sub(container, "ATTRIBUTE-VALUE-XHTML")
            _xhtml(_sub(attribute, "THE-VALUE"), str(value))
        else:
            attribute = _sub(container, f"ATTRIBUTE-VALUE-{kind.tag}", THE_VALUE=str(value))
        _sub(
            _sub(attribute, "DEFINITION"),
            f"ATTRIBUTE-DEFINITION-{kind.tag}-REF",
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


def _relations(parent: ET.Element, spec: Spec, changed: str) -> None:
    """A SPEC-RELATION from every requirement to the clause it traces to."""
    relations = _sub(parent, "SPEC-RELATIONS")
    for requirement in spec.requirements:
        source = identifier(spec.document.id, "requirement", requirement.id)
        target = identifier(spec.document.id, "clause", requirement.traced_clause)
        relation = _sub(
            relations,
            "SPEC-RELATION",
            IDENTIFIER=identifier(spec.document.id, "relation", requirement.id),
            LAST_CHANGE=changed,
        )
        _sub(_sub(relation, "SOURCE"), "SPEC-OBJECT-REF", source)
        _sub(_sub(relation, "TARGET"), "SPEC-OBJECT-REF", target)
        _sub(_sub(relation, "TYPE"), "SPEC-RELATION-TYPE-REF", type_id(names.TRACES_TO_TYPE))


def export_reqif(spec: Spec, verdicts: Mapping[str, str] | None = None) -> bytes:
    """The spec's requirements as a ReqIF 1.0 document (UTF-8 bytes).

    `verdicts` (requirement id -> verdict word, from a results file) fills ECSS.Verdict.
    """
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
    _datatypes(content, changed)
    types = _sub(content, "SPEC-TYPES")
    object_types = (
        (names.REQUIREMENT_TYPE, names.REQUIREMENT_ATTRIBUTES),
        (names.HEADING_TYPE, names.HEADING_ATTRIBUTES),
        (names.CLAUSE_TYPE, names.CLAUSE_ATTRIBUTES),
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
    _spec_type(types, "SPEC-RELATION-TYPE", names.TRACES_TO_TYPE, (), changed)

    groups = chapters(spec, verdicts)
    clauses = clause_records(spec)
    if clauses:
        groups.append((_heading(spec, len(groups) + 1, names.CLAUSES_CHAPTER), clauses))
    objects = _sub(content, "SPEC-OBJECTS")
    for heading, records in groups:
        for record in (heading, *records):
            _object(objects, record, changed)
    _relations(content, spec, changed)

    specification = _sub(
        _sub(content, "SPECIFICATIONS"),
        "SPECIFICATION",
        IDENTIFIER=identifier(document.id, "specification"),
        LAST_CHANGE=changed,
        LONG_NAME=document.title or document.id,
    )
    _sub(_sub(specification, "TYPE"), "SPECIFICATION-TYPE-REF", type_id(names.SPECIFICATION_TYPE))
    _values(specification, names.SPECIFICATION_TYPE, specification_values(spec))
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
