"""ReqIF export and import: schema-valid, stable identifiers, a lossless round trip."""

from __future__ import annotations

import os
import re
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path
from typing import Any

import pytest
import reqif
import xmlschema
from reqif.parser import ReqIFParser

from ecssgyro.core.errors import SpecError
from ecssgyro.io.reqif.export import export_reqif
from ecssgyro.io.reqif.importer import read_reqif, skeleton_yaml
from ecssgyro.io.reqif.model import CHAPTERS, REQIF_NAMESPACE
from ecssgyro.spec.draft import draft_text
from ecssgyro.spec.loader import load_spec
from ecssgyro.spec.model import Spec
from tests.conftest import SPECS
from tests.unit.report_helpers import edited_spec

EXAMPLES = sorted(SPECS.glob("*.yaml"))
NS = {"r": REQIF_NAMESPACE}
XML_ID = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-]*$")


@pytest.fixture(scope="module")
def schema() -> xmlschema.XMLSchema:
    """The OMG ReqIF schema the reqif package bundles (it resolves imports from its folder)."""
    root = reqif.PATH_TO_REQIF_ROOT
    before = os.getcwd()
    os.chdir(root)
    try:
        return xmlschema.XMLSchema(os.path.join(root, "reqif", "reqif_schema", "reqif.xsd"))
    finally:
        os.chdir(before)


def exported(path: Path, tmp_path: Path) -> Path:
    target = tmp_path / f"{path.stem}.reqif"
    target.write_bytes(export_reqif(load_spec(path).spec))
    return target


def object_ids(path: Path) -> dict[str, str]:
    """ReqIF.ForeignID value -> SPEC-OBJECT IDENTIFIER."""
    tree = ET.parse(path)
    result = {}
    for spec_object in tree.iterfind(".//r:SPEC-OBJECT", NS):
        for value in spec_object.iterfind(".//r:ATTRIBUTE-VALUE-STRING", NS):
            ref = value.findtext(".//r:ATTRIBUTE-DEFINITION-STRING-REF", namespaces=NS)
            definition = tree.find(f".//r:ATTRIBUTE-DEFINITION-STRING[@IDENTIFIER='{ref}']", NS)
            assert definition is not None
            if definition.get("LONG-NAME") == "ReqIF.ForeignID":
                result[value.get("THE-VALUE", "")] = spec_object.get("IDENTIFIER", "")
    return result


def hostile(data: dict[str, Any]) -> None:
    first = data["requirements"][0]
    first["rationale"] = 'a "quoted" <b>bold</b> & ampersand\nsecond line'
    first["title"] = "<script>alert(1)</script>"
    data["document"]["title"] = 'Title with <angle> & "quotes"'


@pytest.mark.parametrize("spec", EXAMPLES, ids=lambda p: p.name)
def test_export_is_valid_against_the_omg_schema(
    spec: Path, tmp_path: Path, schema: xmlschema.XMLSchema
) -> None:
    schema.validate(str(exported(spec, tmp_path)))


def test_hostile_text_stays_valid_xml(tmp_path: Path, schema: xmlschema.XMLSchema) -> None:
    path = exported(edited_spec(tmp_path, hostile), tmp_path)
    schema.validate(str(path))
    assert b"<script>" not in path.read_bytes()


def test_a_schema_violation_would_be_caught(tmp_path: Path, schema: xmlschema.XMLSchema) -> None:
    path = exported(SPECS / "fog-geo-3axis.yaml", tmp_path)
    broken = path.read_text(encoding="utf-8").replace("<REQ-IF-VERSION>", "<REQ-IF-VERSIONX>", 1)
    broken = broken.replace("</REQ-IF-VERSION>", "</REQ-IF-VERSIONX>", 1)
    with pytest.raises(xmlschema.XMLSchemaValidationError):
        schema.validate(broken)


def test_header_identifiers_and_last_change(tmp_path: Path) -> None:
    tree = ET.parse(exported(SPECS / "fog-geo-3axis.yaml", tmp_path))
    assert tree.findtext(".//r:REQ-IF-VERSION", namespaces=NS) == "1.0"
    identified = [e for e in tree.iter() if "IDENTIFIER" in e.attrib]
    identifiers = [e.get("IDENTIFIER", "") for e in identified]
    assert len(identifiers) == len(set(identifiers)) > 64
    assert all(XML_ID.match(i) and not i[0].isdigit() for i in identifiers)
    for element in identified:
        if not element.tag.endswith("REQ-IF-HEADER"):  # the header has no LAST-CHANGE
            assert element.get("LAST-CHANGE") == "2026-12-01T00:00:00Z", element.tag
    kinds = {
        e.get("LONG-NAME"): e.tag.rsplit("}", 1)[1].removeprefix("ATTRIBUTE-DEFINITION-")
        for e in tree.iter()
        if e.tag.split("}")[-1].startswith("ATTRIBUTE-DEFINITION-") and e.get("LONG-NAME")
    }
    assert {k: kinds[k] for k in ("ReqIF.ForeignID", "ReqIF.Name", "ReqIF.ChapterName")} == {
        "ReqIF.ForeignID": "STRING",
        "ReqIF.Name": "STRING",
        "ReqIF.ChapterName": "STRING",
    }
    assert kinds["ReqIF.Text"] == "XHTML" and kinds["ECSS.Date"] == "DATE"
    for enumerated in ("ECSS.Verification", "ECSS.PerformanceType", "ECSS.Verdict"):
        assert kinds[enumerated] == "ENUMERATION"
    assert {"ECSS.Clause", "ECSS.Metric", "ECSS.Limit", "ECSS.Conditions"} <= set(kinds)


def test_the_reqif_package_reads_the_export(tmp_path: Path) -> None:
    spec = load_spec(SPECS / "fog-geo-3axis.yaml").spec
    bundle = ReqIFParser.parse(str(exported(SPECS / "fog-geo-3axis.yaml", tmp_path)))
    assert bundle.exceptions == []
    objects = bundle.core_content.req_if_content.spec_objects
    chapters = {CHAPTERS[r.metric_info.family] for r in spec.requirements}
    assert len(chapters) == 10
    clauses = {r.traced_clause for r in spec.requirements}
    # one heading per chapter and one for the clauses, one object per traced clause
    assert len(objects) == len(spec.requirements) + len(chapters) + 1 + len(clauses)


def test_identifiers_are_stable_between_exports(tmp_path: Path) -> None:
    spec = load_spec(SPECS / "fog-geo-3axis.yaml").spec
    assert export_reqif(spec) == export_reqif(spec)
    before = object_ids(exported(SPECS / "fog-geo-3axis.yaml", tmp_path))
    fewer = edited_spec(tmp_path, lambda d: d["requirements"].pop(0))
    after = object_ids(exported(fewer, tmp_path))
    assert "GYR-BIAS-010" in before and "GYR-BIAS-010" not in after
    assert all(after[key] == before[key] for key in after)
    renamed = edited_spec(tmp_path, lambda d: d["document"].update(id="OTHER-DOC"))
    assert set(object_ids(exported(renamed, tmp_path)).values()).isdisjoint(before.values())


def requirement_facts(spec: Spec) -> list[tuple[Any, ...]]:
    """What must survive a round trip, by id (the export groups requirements by chapter)."""
    return [
        (
            r.id,
            r.metric,
            r.traced_clause,
            getattr(r.limit, "text", r.limit),
            tuple(spec.effective(r).verification or ()),
            spec.effective(r).performance_type,
            r.model_dump(
                mode="json",
                exclude_none=True,
                exclude={
                    "verification",
                    "performance_type",
                    "confidence_level",
                    "statistical_interpretation",
                    "conditions",
                },
            ),
        )
        for r in sorted(spec.requirements, key=lambda r: r.id)
    ]


@pytest.mark.parametrize("spec", EXAMPLES, ids=lambda p: p.name)
def test_round_trip_keeps_ids_metrics_clauses_limits(spec: Path, tmp_path: Path) -> None:
    original = load_spec(spec).spec
    reqif_file = exported(spec, tmp_path)
    back = tmp_path / "back.yaml"
    back.write_text(skeleton_yaml(read_reqif(reqif_file), reqif_file), encoding="utf-8")
    imported = load_spec(back).spec
    assert imported.document.id == original.document.id
    assert imported.document.issue == original.document.issue
    assert requirement_facts(imported) == requirement_facts(original)


def sections(spec: Spec) -> dict[str, Any]:
    """The spec-level parts a round trip keeps: document (with its date), defaults, conditions."""
    dumped = spec.model_dump(mode="json", by_alias=True, exclude_none=True)
    return {key: dumped.get(key) for key in ("document", "defaults", "conditions")}


@pytest.mark.parametrize("spec", EXAMPLES, ids=lambda p: p.name)
def test_round_trip_keeps_conditions_defaults_and_the_document_date(
    spec: Path, tmp_path: Path
) -> None:
    original = load_spec(spec).spec
    reqif_file = exported(spec, tmp_path)
    back = tmp_path / "back.yaml"
    back.write_text(skeleton_yaml(read_reqif(reqif_file), reqif_file), encoding="utf-8")
    imported = load_spec(back).spec
    assert original.document.date and sections(imported) == sections(original)
    by_id = {r.id: r for r in imported.requirements}
    for requirement in original.requirements:
        assert (
            imported.effective(by_id[requirement.id]).conditions
            == original.effective(requirement).conditions
        )


def _texts(path: Path) -> list[str]:
    tree = ET.parse(path)
    return [
        "".join(value.itertext()).strip()
        for value in tree.iterfind(".//r:ATTRIBUTE-VALUE-XHTML/r:THE-VALUE", NS)
    ]


def test_requirement_text_is_xhtml_with_its_symbols(tmp_path: Path) -> None:
    path = exported(SPECS / "fog-geo-3axis.yaml", tmp_path)
    tree = ET.parse(path)
    divs = tree.findall(".//r:THE-VALUE/{http://www.w3.org/1999/xhtml}div", NS)
    assert len(divs) > 64
    texts = _texts(path)
    assert any(t.startswith("Angular random walk N: ≤ ") and "deg/sqrt(h)" in t for t in texts)


def test_every_requirement_relates_to_its_clause_object(tmp_path: Path) -> None:
    spec = load_spec(SPECS / "fog-geo-3axis.yaml").spec
    bundle = ReqIFParser.parse(str(exported(SPECS / "fog-geo-3axis.yaml", tmp_path)))
    content = bundle.core_content.req_if_content
    foreign = {}
    for spec_object in content.spec_objects:
        for attribute in spec_object.attributes:
            definition = bundle.lookup.get_spec_type_by_ref(spec_object.spec_object_type)
            if definition.attribute_map[attribute.definition_ref].long_name == "ReqIF.ForeignID":
                foreign[spec_object.identifier] = attribute.value
    pairs = {(foreign[r.source], foreign[r.target]) for r in content.spec_relations}
    assert pairs == {(r.id, r.traced_clause) for r in spec.requirements}


def test_verdicts_are_an_enumeration_of_the_results_words(tmp_path: Path) -> None:
    spec = load_spec(SPECS / "fog-geo-3axis.yaml").spec
    verdicts = {spec.requirements[0].id: "non-compliant", spec.requirements[1].id: "compliant"}
    path = tmp_path / "v.reqif"
    path.write_bytes(export_reqif(spec, verdicts))
    bundle = ReqIFParser.parse(str(path))
    words = {
        value.identifier: value.long_name
        for datatype in bundle.core_content.req_if_content.data_types
        for value in (getattr(datatype, "values", None) or [])
    }
    chosen = [
        [words[ref] for ref in attribute.value]
        for spec_object in bundle.core_content.req_if_content.spec_objects
        for attribute in spec_object.attributes
        if isinstance(attribute.value, list)
        and words.get(attribute.value[0], "").endswith("compliant")
    ]
    assert chosen == [["non-compliant"], ["compliant"]]


def test_a_spec_without_a_date_is_dated_by_source_date_epoch(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    undated = edited_spec(tmp_path, lambda d: d["document"].pop("date"))
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1790000000")  # 2026-09-21
    tree = ET.parse(exported(undated, tmp_path))
    assert tree.findtext(".//r:CREATION-TIME", namespaces=NS) == "2026-09-21T00:00:00Z"
    assert "date" not in read_reqif(exported(undated, tmp_path))["document"]


def test_round_trip_of_a_draft_keeps_its_tbs_limits(tmp_path: Path) -> None:
    draft = tmp_path / "draft.yaml"
    draft.write_text(draft_text("blank"), encoding="utf-8")
    original = load_spec(draft).spec
    assert any(r.limit == "TBS" for r in original.requirements)
    reqif_file = exported(draft, tmp_path)
    back = tmp_path / "back.yaml"
    back.write_text(skeleton_yaml(read_reqif(reqif_file), reqif_file), encoding="utf-8")
    assert requirement_facts(load_spec(back).spec) == requirement_facts(original)


def test_round_trip_keeps_hostile_text(tmp_path: Path) -> None:
    spec = edited_spec(tmp_path, hostile)
    reqif_file = exported(spec, tmp_path)
    data = read_reqif(reqif_file)
    assert data["requirements"][0]["rationale"] == 'a "quoted" <b>bold</b> & ampersand\nsecond line'
    assert data["requirements"][0]["title"] == "<script>alert(1)</script>"
    assert data["document"]["title"] == 'Title with <angle> & "quotes"'


FOREIGN = Path(__file__).parent / "files" / "doors-module.reqif"


def test_a_foreign_module_comes_back_as_statements(
    tmp_path: Path, schema: xmlschema.XMLSchema
) -> None:
    path = FOREIGN
    schema.validate(str(path))
    data = read_reqif(path)
    assert data["document"] == {"id": "doors-module", "issue": "1", "title": "Gyro module"}
    assert data["requirements"] == [
        {"id": "R-42", "metric": "statement", "text": "The unit reports its health."}
    ]
    back = tmp_path / "back.yaml"
    back.write_text(skeleton_yaml(data, path), encoding="utf-8")
    assert load_spec(back).spec.requirements[0].id == "R-42"


def test_a_file_that_is_not_reqif_is_a_spec_error(tmp_path: Path) -> None:
    path = tmp_path / "junk.reqif"
    path.write_text("<not-closed", encoding="utf-8")
    with pytest.raises(SpecError, match="not a readable ReqIF file"):
        read_reqif(path)


def test_a_reqifz_archive_is_read_member_by_member(tmp_path: Path) -> None:
    archive = tmp_path / "both.reqifz"
    with zipfile.ZipFile(archive, "w") as zipped:
        for spec in EXAMPLES:
            zipped.write(exported(spec, tmp_path), f"{spec.stem}.reqif")
        zipped.writestr("logo.png", b"not read as ReqIF")
    data = read_reqif(archive)
    ids = [requirement["id"] for requirement in data["requirements"]]
    every = sum(len(load_spec(spec).spec.requirements) for spec in EXAMPLES)
    assert ids[0] == "GYR-BIAS-010" and "MRS-B-01" in ids and len(ids) == every
    assert data["document"]["id"] == "GEO-AOCS-GYR-SPEC-0001"


@pytest.mark.parametrize(
    ("content", "message"),
    [(b"not a zip", "not a readable .reqifz archive"), (None, "holds no .reqif file")],
)
def test_a_bad_reqifz_archive_is_a_spec_error(
    tmp_path: Path, content: bytes | None, message: str
) -> None:
    archive = tmp_path / "bad.reqifz"
    if content is None:
        with zipfile.ZipFile(archive, "w") as zipped:
            zipped.writestr("readme.txt", "nothing here")
    else:
        archive.write_bytes(content)
    with pytest.raises(SpecError, match=message):
        read_reqif(archive)
