"""`ecssgyro export reqif` and `ecssgyro import reqif` as a user runs them."""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from ecssgyro.spec.loader import load_spec
from tests.conftest import SPECS

MEMS = str(SPECS / "mems-leo-smallsat.yaml")


def test_export_then_import_gives_a_loadable_skeleton(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    reqif_file = tmp_path / "mems.reqif"
    assert main(["export", "reqif", MEMS, "-o", str(reqif_file)]) == 0
    assert "(55 requirements)" in capsys.readouterr().out
    skeleton = tmp_path / "back.yaml"
    assert main(["import", "reqif", str(reqif_file), "-o", str(skeleton)]) == 0
    out = capsys.readouterr().out
    assert f"next: ecssgyro check {skeleton}" in out
    spec = load_spec(skeleton).spec
    assert [r.id for r in spec.requirements][:3] == ["MRS-B-01", "MRS-B-02", "MRS-B-03"]


def test_import_never_overwrites_without_force(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    reqif_file = tmp_path / "mems.reqif"
    assert main(["export", "reqif", MEMS, "-o", str(reqif_file)]) == 0
    skeleton = tmp_path / "mine.yaml"
    skeleton.write_text("my own work\n", encoding="utf-8")
    assert main(["import", "reqif", str(reqif_file), "-o", str(skeleton)]) == 2
    assert "not overwriting" in capsys.readouterr().err
    assert skeleton.read_text(encoding="utf-8") == "my own work\n"
    assert main(["import", "reqif", str(reqif_file), "-o", str(skeleton), "--force"]) == 0
    assert skeleton.read_text(encoding="utf-8").count("- id: MRS-") == 55


def test_export_never_overwrites_without_force(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    reqif_file = tmp_path / "mems.reqif"
    reqif_file.write_text("older export")
    assert main(["export", "reqif", MEMS, "-o", str(reqif_file)]) == 2
    assert "not overwriting" in capsys.readouterr().err
    assert main(["export", "reqif", MEMS, "-o", str(reqif_file), "--force"]) == 0
    assert reqif_file.read_bytes().startswith(b"<?xml")
    # an import never writes over the file it reads, even with --force
    assert main(["import", "reqif", str(reqif_file), "-o", str(reqif_file), "--force"]) == 2
    assert "also an input" in capsys.readouterr().err


def test_unreadable_input_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    junk = tmp_path / "junk.reqif"
    junk.write_bytes(b"\x00\xff not xml")
    assert main(["import", "reqif", str(junk), "-o", str(tmp_path / "s.yaml")]) == 2
    assert capsys.readouterr().err.startswith("error: ")
    assert (
        main(["import", "reqif", str(tmp_path / "none.reqif"), "-o", str(tmp_path / "s.yaml")]) == 2
    )
    assert "does not exist" in capsys.readouterr().err
    assert not (tmp_path / "s.yaml").exists()


def test_export_reports_a_broken_spec_at_its_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "spec.yaml"
    spec.write_text(
        "document:\n  id: X\nrequirements:\n  - id: A\n    metric: noise.arw\n    limit: 1 Hz\n"
    )
    assert main(["export", "reqif", str(spec), "-o", str(tmp_path / "x.reqif")]) == 2
    assert f"{spec}:6:" in capsys.readouterr().err


def test_export_with_results_carries_each_verdict(tmp_path: Path) -> None:
    import json

    from ecssgyro.io.reqif.export import enum_value_id
    from tests.unit.matrix_helpers import make_results

    results = make_results()
    first = results.requirements[0].model_copy(update={"id": "MRS-B-01"})
    results = results.model_copy(update={"requirements": [first]})
    results_file = tmp_path / "results.json"
    results_file.write_text(json.dumps(results.model_dump(mode="json")), encoding="utf-8")
    reqif_file = tmp_path / "mems.reqif"
    assert (
        main(["export", "reqif", MEMS, "-o", str(reqif_file), "--results", str(results_file)]) == 0
    )
    text = reqif_file.read_text(encoding="utf-8")
    assert text.count(f"<ENUM-VALUE-REF>{enum_value_id('Verdict', first.verdict)}<") == 1
