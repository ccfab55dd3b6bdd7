"""simulate --scheduler: the units and profiles spread over the workers write the same
files as one process."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from tests.cluster.conftest import ECSSGYRO, FMM, STATIC


def _simulate(folder: Path, out: Path, *extra: str) -> None:
    profiles = []
    for name, seconds in (("one", 300), ("two", 200)):
        path = folder / f"{name}.yaml"
        path.write_text(
            STATIC.replace("name: static", f"name: {name}").replace("3600 s", f"{seconds} s"),
            encoding="utf-8",
        )
        profiles += ["-p", str(path)]
    done = subprocess.run(
        [
            str(ECSSGYRO),
            "simulate",
            str(FMM / "astrix120-fog.yaml"),
            *profiles,
            "-n",
            "2",
            "--seed",
            "9",
            "--format",
            "npz,csv",
            "-o",
            str(out),
            "-q",
            *extra,
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr


def _files(folder: Path) -> dict[str, bytes]:
    return {
        p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*") if p.is_file()
    }


@pytest.mark.slow
def test_simulate_on_a_local_cluster_writes_the_files_of_one_process(tmp_path: Path) -> None:
    _simulate(tmp_path, tmp_path / "alone")
    _simulate(tmp_path, tmp_path / "spread", "--scheduler", "local:2")
    alone, spread = _files(tmp_path / "alone"), _files(tmp_path / "spread")
    assert len(alone) == 2 * 2 * 6 * 2 + 1  # units x profiles x records x formats + campaign
    assert spread == alone
    assert not list(tmp_path.glob(".spread.*"))  # no staged folder left behind
