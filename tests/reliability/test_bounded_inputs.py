"""Class 4 of issue 17: YAML limits hold while reading, for every YAML the tool reads; and
class 10: the same results give the same XLSX bytes whatever the clock."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from ecssgyro.core.errors import SpecError
from ecssgyro.core.yaml import MAX_BYTES, MAX_NODES
from ecssgyro.data.campaign import load_campaign
from ecssgyro.io.xlsx import render_xlsx
from ecssgyro.report.tables import Column, Table
from ecssgyro.sim.run import load_gyro_model, load_profile
from ecssgyro.spec.loader import load_spec

READERS: dict[str, Callable[[Path], object]] = {
    "spec": load_spec,
    "campaign": load_campaign,
    "FMM model": load_gyro_model,
    "profile": load_profile,
}

HOSTILE: dict[str, tuple[Callable[[], bytes], str]] = {
    # name: (the document, words of the limit the error names)
    "a 4.8 MB list": (lambda: b"- 1\n" * 1_200_000, f"more than {MAX_NODES} values"),
    "a 1.5 MB mapping": (
        lambda: "".join(f"k{i}: {i}\n" for i in range(160_000)).encode(),
        f"more than {MAX_NODES} values",
    ),
    "6 MB of one comment": (lambda: b"#" + b"x" * 6_000_000, f"at most {MAX_BYTES} bytes"),
    "10 000 open brackets": (lambda: b"a: " + b"[" * 10_000, "levels deep"),
}


@pytest.mark.parametrize("reader", sorted(READERS))
@pytest.mark.parametrize("hostile", sorted(HOSTILE))
def test_every_yaml_reader_refuses_an_oversized_document_quickly(
    reader: str, hostile: str, tmp_path: Path
) -> None:
    make, words = HOSTILE[hostile]
    path = tmp_path / "input.yaml"
    path.write_bytes(make())
    started = time.perf_counter()
    with pytest.raises(SpecError, match=words):
        READERS[reader](path)
    # before, the list took 222 s and 1.8 GB; the bound holds on a loaded 2-core machine
    assert time.perf_counter() - started < 15.0


def test_an_endless_device_is_refused_after_the_byte_limit(tmp_path: Path) -> None:
    zero = Path("/dev/zero")
    if not zero.exists():
        pytest.skip("no /dev/zero here")
    with pytest.raises(SpecError, match="at most"):
        load_spec(zero)


def test_the_aa_filter_declaration_goes_through_the_same_reader(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "filter.yaml"
    path.write_bytes(b"- 1\n" * 300_000)
    assert main(["aa-filter", str(path)]) == 2
    assert f"more than {MAX_NODES} values" in capsys.readouterr().err


def test_the_same_tables_give_the_same_workbook_bytes_whatever_the_clock() -> None:
    tables = [Table("matrix", "Matrix", (Column("Verdict"),), (("C",), ("=1+1",)))]
    first = render_xlsx(tables, title="matrix", date="2026-12-01")
    time.sleep(2.1)  # zip entry times have a 2 s resolution
    assert render_xlsx(tables, title="matrix", date="2026-12-01") == first
