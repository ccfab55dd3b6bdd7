"""The ReqIF export as StrictDoc reads it: `strictdoc convert` to SDoc, then its JSON export.

StrictDoc parses the SDoc it wrote again for the JSON export, so a relation to a clause it
cannot find, or a broken enumeration, fails there; the JSON then shows what an engineer sees.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from ecssgyro.io.reqif.export import export_reqif, requirement_text
from ecssgyro.spec.loader import load_spec
from tests.conftest import SPECS


def _strictdoc() -> str:
    found = shutil.which("strictdoc", path=str(Path(sys.executable).parent))
    if found is None:
        pytest.skip("StrictDoc is not installed: pip install strictdoc (the `test` extra has it)")
    return found


def _nodes(node: dict[str, Any]) -> list[dict[str, Any]]:
    found = []
    for child in node.get("NODES", []):
        found.append(child)
        found.extend(_nodes(child))
    return found


@pytest.mark.parametrize("spec_file", ["fog-geo-3axis.yaml", "mems-leo-smallsat.yaml"])
def test_strictdoc_keeps_ids_texts_symbols_enumerations_and_relations(
    tmp_path: Path, spec_file: str
) -> None:
    strictdoc = _strictdoc()
    spec = load_spec(SPECS / spec_file).spec
    verdicts = {spec.requirements[0].id: "partially-compliant"}
    reqif_file = tmp_path / "spec.reqif"
    reqif_file.write_bytes(export_reqif(spec, verdicts))
    sdoc_dir, out_dir = str(tmp_path / "sdoc"), str(tmp_path / "out")
    for command in (
        [strictdoc, "convert", str(reqif_file), sdoc_dir],
        [strictdoc, "export", sdoc_dir, "--formats", "json", "--output-dir", out_dir],
    ):
        done = subprocess.run(command, capture_output=True, text=True, cwd=tmp_path, check=False)
        assert done.returncode == 0, done.stdout + done.stderr
    (document,) = json.loads((tmp_path / "out" / "json" / "index.json").read_text())["DOCUMENTS"]
    assert document["TITLE"] == spec.document.title
    nodes = _nodes(document)
    requirements = {n["UID"]: n for n in nodes if n["_NODE_TYPE"] == "REQUIREMENT"}
    clauses = {n["UID"]: n for n in nodes if n["_NODE_TYPE"] == "CLAUSE"}
    assert list(requirements) == [r.id for r in _in_chapter_order(spec)]
    for requirement in spec.requirements:
        node = requirements[requirement.id]
        assert node["STATEMENT"].strip() == requirement_text(spec, requirement)
        assert node["ECSS_METRIC"] == requirement.metric
        assert node["RELATIONS"] == [{"TYPE": "Parent", "VALUE": requirement.traced_clause}]
        assert requirement.traced_clause in clauses
        methods = spec.effective(requirement).verification or []
        assert node.get("ECSS_VERIFICATION", "") == ", ".join(methods)
    assert sum("≤" in n["STATEMENT"] for n in requirements.values()) > 30
    first = requirements[spec.requirements[0].id]
    assert first["ECSS_VERDICT"] == "partially-compliant"
    (sdoc,) = (tmp_path / "sdoc").glob("*.sdoc")
    grammar = sdoc.read_text(encoding="utf-8").split("[[HEADING]]", 1)[0]
    assert "TYPE: MultipleChoice(test, analysis, review-of-design, inspection)" in grammar
    assert "TYPE: SingleChoice(max, 1-sigma, 68%, 95%, 99.7%, peak-to-peak, TBS)" in grammar


def _in_chapter_order(spec: Any) -> list[Any]:
    from ecssgyro.io.reqif.model import CHAPTERS

    chapters: dict[str, list[Any]] = {}
    for requirement in spec.requirements:
        chapter = CHAPTERS.get(requirement.metric_info.family, "Other requirements")
        chapters.setdefault(chapter, []).append(requirement)
    return [r for group in chapters.values() for r in group]
