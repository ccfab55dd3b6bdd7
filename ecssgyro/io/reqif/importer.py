"""Read a ReqIF file back into a spec skeleton: the document and its requirements.

A file that ecssgyro exported comes back whole: the document with its date, the defaults
and condition sets, every requirement with its id, metric, clause, limit, conditions,
verification and parameters. A file from another tool (a DOORS module) comes back as
free-text `statement` requirements keyed by ReqIF.ForeignID, with ReqIF.Text as their text,
for the author to turn into measurable ones. The other sections of a spec (timing,
outputs, ...) are not in a ReqIF export; `ecssgyro check` lists what is still to be written.
"""

from __future__ import annotations

import contextlib
import json
import re
import xml.etree.ElementTree as ET
import zipfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import yaml
from reqif.models.error_handling import ReqIFXMLParsingError, ReqIFZParsingError
from reqif.parser import ReqIFParser, ReqIFZParser
from reqif.reqif_bundle import ReqIFBundle

from ecssgyro.core.errors import Location, SpecError, excerpt
from ecssgyro.core.quantities import TBS
from ecssgyro.core.yaml import MAX_DEPTH, parse_yaml
from ecssgyro.io.reqif import model as names
from ecssgyro.spec.model import default_clause
from ecssgyro.standard.metrics import METRICS_BY_NAME

_ID = re.compile(r"^[A-Za-z][A-Za-z0-9_.\-]*$")


_LINE_BREAK = re.compile(r"<(?:\w+:)?br\s*/?>")


def _text_of(attribute: Any, enum_words: dict[str, str]) -> str:
    """An attribute's value as text: a string as written, an enumeration's words joined by
    commas, a date's day, the plain text of XHTML (a line break for each ``<br/>``)."""
    value = attribute.value
    kind = getattr(attribute.attribute_type, "name", "")
    if isinstance(value, list):
        return ", ".join(enum_words.get(str(item), str(item)) for item in value)
    if kind == "DATE":
        return str(value)[:10]
    if kind != "XHTML":
        return str(value)
    markup = _LINE_BREAK.sub("\n", attribute.value_stripped_xhtml or str(value))
    with contextlib.suppress(ET.ParseError):
        markup = "".join(ET.fromstring(f"<root>{markup}</root>").itertext())
    return "\n".join(" ".join(line.split()) for line in markup.strip().split("\n"))


def _enum_words(bundle: ReqIFBundle) -> dict[str, str]:
    """Enumeration value id -> its word (the embedded value's text, else its long name)."""
    content = bundle.core_content.req_if_content if bundle.core_content else None
    words: dict[str, str] = {}
    for datatype in (content.data_types if content else None) or []:
        for value in getattr(datatype, "values", None) or []:
            words[value.identifier] = value.other_content or value.long_name or value.key or ""
    return words


def _definitions(bundle: ReqIFBundle) -> tuple[dict[str, str], dict[str, str]]:
    """Attribute definition id -> long name, and spec type id -> long name."""
    attributes: dict[str, str] = {}
    types: dict[str, str] = {}
    content = bundle.core_content.req_if_content if bundle.core_content else None
    for spec_type in (content.spec_types if content else None) or []:
        types[spec_type.identifier] = spec_type.long_name or ""
        definitions = getattr(spec_type, "attribute_definitions", None) or getattr(
            spec_type, "spec_attributes", None
        )
        for definition in definitions or []:
            attributes[definition.identifier] = definition.long_name or definition.identifier
    return attributes, types


#: The longest attribute value imported: a requirement's text, never a data dump.
MAX_VALUE_CHARS = 100_000


def _values(attributes: Any, names_by_id: dict[str, str], words: dict[str, str]) -> dict[str, str]:
    values = {}
    for attribute in attributes or []:
        name = names_by_id.get(attribute.definition_ref, attribute.definition_ref)
        text = _text_of(attribute, words)
        if len(text) > MAX_VALUE_CHARS:
            raise SpecError(
                f"attribute {excerpt(name)} holds {len(text)} characters; an imported value "
                f"is at most {MAX_VALUE_CHARS}",
                hint="shorten the value in the requirements tool, or leave it out of the export",
            )
        values[name] = text
    return values


def _objects_in_order(bundle: ReqIFBundle) -> Iterator[Any]:
    """Spec objects in the order of the first specification's hierarchy, then any left over."""
    content = bundle.core_content.req_if_content if bundle.core_content else None
    objects = list((content.spec_objects if content else None) or [])
    by_id = {spec_object.identifier: spec_object for spec_object in objects}
    seen: set[str] = set()
    for specification in (content.specifications if content else None) or []:
        for node in bundle.iterate_specification_hierarchy(specification):
            if node.spec_object in by_id and node.spec_object not in seen:
                seen.add(node.spec_object)
                yield by_id[node.spec_object]
    for spec_object in objects:
        if spec_object.identifier not in seen:
            yield spec_object


def _specification_values(bundle: ReqIFBundle) -> dict[str, str]:
    content = bundle.core_content.req_if_content if bundle.core_content else None
    specifications = (content.specifications if content else None) or []
    if not specifications:
        return {}
    return _values(specifications[0].values, _definitions(bundle)[0], _enum_words(bundle))


def _json_object(values: dict[str, str], attribute: str, owner: str = "") -> dict[str, Any]:
    """A JSON object ecssgyro wrote into an attribute, or a SpecError that names it."""
    if not values.get(attribute):
        return {}
    try:
        data = json.loads(values[attribute])
    except (json.JSONDecodeError, RecursionError):
        data = None
    if isinstance(data, dict) and _nesting(data) > MAX_DEPTH:
        raise SpecError(
            f"{owner}{attribute} is nested more than {MAX_DEPTH} levels deep",
            hint="a requirement's parameters are a flat mapping of quantities",
        )
    if not isinstance(data, dict):
        raise SpecError(
            f"{owner}{attribute} is not a JSON object",
            hint="export the spec again with ecssgyro export reqif",
        )
    return data


def _document(values: dict[str, str], bundle: ReqIFBundle, source: Path) -> dict[str, Any]:
    header = bundle.req_if_header
    title = values.get(names.NAME) or (header.title if header else None) or ""
    document_id = values.get(names.DOCUMENT_ID) or _safe_id(source.stem, set())
    document: dict[str, Any] = {"id": document_id, "issue": values.get(names.ISSUE) or "1"}
    if title and title != document_id:
        document["title"] = title
    document.update(_json_object(values, names.DOCUMENT))
    if values.get(names.DATE):
        document["date"] = values[names.DATE]
    return document


def _safe_id(text: str, taken: set[str]) -> str:
    """A requirement id the spec accepts, unique among `taken`."""
    candidate = re.sub(r"[^A-Za-z0-9_.\-]+", "-", text.strip()).strip("-") or "REQ"
    if not _ID.match(candidate):
        candidate = f"R-{candidate}"
    unique, number = candidate, 2
    while unique in taken:
        unique, number = f"{candidate}-{number}", number + 1
    taken.add(unique)
    return unique


#: Attributes a requirement may leave to the spec defaults, where TBS is allowed.
_DEFAULTABLE = {
    names.PERFORMANCE_TYPE: "performance_type",
    names.CONFIDENCE_LEVEL: "confidence_level",
    names.INTERPRETATION: "statistical_interpretation",
}


def _requirement(
    values: dict[str, str],
    taken: set[str],
    fallback_id: str,
    open_defaults: set[str],
    default_conditions: str | None,
) -> dict[str, Any]:
    """One requirement's data; attributes exported as TBS go to `open_defaults` instead."""
    metric_name = values.get(names.METRIC, "")
    metric = METRICS_BY_NAME.get(metric_name)
    requirement: dict[str, Any] = {
        "id": _safe_id(values.get(names.FOREIGN_ID) or fallback_id, taken),
        "metric": metric_name if metric else "statement",
    }
    if metric is None:
        requirement["text"] = values.get(names.TEXT) or values.get(names.NAME) or ""
        if metric_name:
            requirement["note"] = f"imported with unknown metric '{metric_name}'"
        return requirement
    title = values.get(names.NAME)
    if title and title != metric.title:
        requirement["title"] = title
    if values.get(names.LIMIT):
        requirement["limit"] = values[names.LIMIT]
    for attribute, key in (*_DEFAULTABLE.items(), (names.RATIONALE, "rationale")):
        if values.get(attribute) == TBS and attribute in _DEFAULTABLE:
            open_defaults.add(key)  # a requirement cannot say TBS; the defaults can
        elif values.get(attribute):
            requirement[key] = values[attribute]
    if values.get(names.CONDITIONS) and values[names.CONDITIONS] != default_conditions:
        requirement["conditions"] = values[names.CONDITIONS]
    if values.get(names.VERIFICATION):
        requirement["verification"] = [m.strip() for m in values[names.VERIFICATION].split(",")]
    parameters = _json_object(values, names.PARAMETERS, f"requirement {requirement['id']}: ")
    requirement.update({k: v for k, v in parameters.items() if k not in requirement})
    clause = values.get(names.CLAUSE)
    phase = requirement.get("phase")
    default = default_clause(metric.name, metric.clause, phase if isinstance(phase, str) else None)
    if clause and clause != default:
        requirement["clause"] = clause
    return requirement


def _nesting(value: Any) -> int:
    """How deep lists and mappings nest in JSON data, counted without recursion."""
    deepest, stack = 0, [(value, 1)]
    while stack:
        item, depth = stack.pop()
        if isinstance(item, dict | list):
            deepest = max(deepest, depth)
            if depth <= MAX_DEPTH:  # deeper than the limit is all the answer needs
                children = item.values() if isinstance(item, dict) else item
                stack.extend((child, depth + 1) for child in children)
    return deepest


#: Limits of a .reqifz archive: its members are read whole.
MAX_ARCHIVE_BYTES = 200_000_000
MAX_ARCHIVE_MEMBERS = 1000


def _check_archive(path: Path) -> None:
    """Refuse an archive that would expand to more than the limits before reading it."""
    try:
        with zipfile.ZipFile(path) as archive:
            members = archive.infolist()
    except (zipfile.BadZipFile, OSError) as error:
        raise SpecError(
            f"not a readable .reqifz archive: {error}",
            where=Location(str(path)),
            hint="a .reqifz is a zip of .reqif files",
        ) from None
    if len(members) > MAX_ARCHIVE_MEMBERS or sum(m.file_size for m in members) > MAX_ARCHIVE_BYTES:
        raise SpecError(
            f"{path.name} expands to more than {MAX_ARCHIVE_BYTES // 1_000_000} MB "
            f"or {MAX_ARCHIVE_MEMBERS} files",
            where=Location(str(path)),
            hint="unzip it and import the .reqif files one by one",
        )


def _bundles(path: Path) -> list[ReqIFBundle]:
    """The ReqIF documents of a .reqif file, or of each .reqif member of a .reqifz archive."""
    if not path.is_file():
        raise SpecError(f"{path} does not exist", hint="give the .reqif file to import")
    try:
        if path.suffix.lower() == ".reqifz":
            _check_archive(path)
            archive = ReqIFZParser.parse(str(path))
            bundles = [archive.reqif_bundles[name] for name in sorted(archive.reqif_bundles)]
            if not bundles:
                raise SpecError(
                    f"{path.name} holds no .reqif file",
                    where=Location(str(path)),
                    hint="a .reqifz is a zip of .reqif files",
                )
            return bundles
        return [ReqIFParser.parse(str(path))]
    except (ReqIFXMLParsingError, ReqIFZParsingError, UnicodeDecodeError, ValueError) as error:
        raise SpecError(
            f"not a readable ReqIF file: {error}",
            where=Location(str(path)),
            hint="give a ReqIF 1.0 XML file (.reqif) or a zip of them (.reqifz)",
        ) from None


def read_reqif(path: Path) -> dict[str, Any]:
    """The spec skeleton (plain data) of a ReqIF file or archive."""
    bundles = _bundles(path)
    first = _specification_values(bundles[0])
    defaults = _json_object(first, names.DEFAULTS)
    condition_sets = _json_object(first, names.CONDITION_SETS)
    requirements: list[dict[str, Any]] = []
    taken: set[str] = set()
    open_defaults: set[str] = set()
    for bundle in bundles:
        attribute_names, type_names = _definitions(bundle)
        words = _enum_words(bundle)
        for spec_object in _objects_in_order(bundle):
            type_name = type_names.get(spec_object.spec_object_type, "")
            values = _values(spec_object.attributes, attribute_names, words)
            is_heading = type_name == names.HEADING_TYPE or (
                names.CHAPTER_NAME in values and not values.get(names.TEXT)
            )
            if is_heading or type_name == names.CLAUSE_TYPE:
                continue  # chapters and the standard's clauses are not requirements
            if not (values.get(names.METRIC) or values.get(names.TEXT)):
                continue
            requirement = _requirement(
                values, taken, spec_object.identifier, open_defaults, defaults.get("conditions")
            )
            requirements.append(requirement)
    data: dict[str, Any] = {"ecssgyro": 1, "document": _document(first, bundles[0], path)}
    for key in sorted(open_defaults):
        defaults.setdefault(key, TBS)
    if defaults:
        data["defaults"] = defaults
    if condition_sets:
        data["conditions"] = condition_sets
    data["requirements"] = requirements
    return data


def skeleton_yaml(data: dict[str, Any], source: Path) -> str:
    """The skeleton as YAML, with a comment saying where it came from and what is missing."""
    comment = (
        f"# Imported from {source.name} by `ecssgyro import reqif`: the document and its\n"
        "# requirements, defaults and condition sets. Timing, outputs and the other sections are\n"
        "# not part of a ReqIF export; `ecssgyro check` lists what is still to be written.\n"
    )
    text = comment + yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=100)
    try:
        parse_yaml(text, source.name)  # the limits every spec is read under
    except SpecError as error:
        raise SpecError(
            f"the imported spec would be refused when read: {error.message}",
            where=Location(str(source)),
            hint="the ReqIF carries more, or deeper, data than a spec holds; trim it in the "
            "requirements tool",
        ) from None
    return text
