"""simulate --scheduler: the units and profiles spread over the workers write the same
files as one process."""

from __future__ import annotations

import subprocess
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import pytest

from ecssgyro.core.errors import OutputError
from ecssgyro.sim.run import simulate_campaign
from tests.cluster.conftest import ECSSGYRO, FMM, STATIC


def _profiles(folder: Path, seconds: tuple[int, int] = (120, 60)) -> list[Path]:
    paths = []
    for name, length in zip(("one", "two"), seconds, strict=True):
        path = folder / f"{name}.yaml"
        path.write_text(
            STATIC.replace("name: static", f"name: {name}").replace("3600 s", f"{length} s"),
            encoding="utf-8",
        )
        paths.append(path)
    return paths


def _simulate(folder: Path, out: Path, *extra: str) -> None:
    profiles = [word for path in _profiles(folder, (300, 200)) for word in ("-p", str(path))]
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


def test_units_and_profiles_spread_over_any_executor_write_the_files_of_one_process(
    tmp_path: Path,
) -> None:
    model, profiles = FMM / "astrix120-fog.yaml", _profiles(tmp_path)
    simulate_campaign(model, profiles, tmp_path / "alone", units=2, seed=3, formats=("npz",))
    with ThreadPoolExecutor(2) as pool:
        simulate_campaign(
            model, profiles, tmp_path / "spread", units=2, seed=3, formats=("npz",), executor=pool
        )
    assert _files(tmp_path / "spread") == _files(tmp_path / "alone")


class _Elsewhere(ThreadPoolExecutor):
    """Workers whose files this machine does not see (no shared folder)."""

    def map(self, fn: Any, *iterables: Any, timeout: Any = None, chunksize: int = 1) -> Any:
        for result in super().map(fn, *iterables):
            for path in result[1]:
                path.unlink()
            yield result


def test_records_the_client_cannot_see_are_an_error_and_no_campaign(tmp_path: Path) -> None:
    with _Elsewhere(1) as pool, pytest.raises(OutputError, match="share at the same path"):
        simulate_campaign(
            FMM / "astrix120-fog.yaml",
            _profiles(tmp_path),
            tmp_path / "out",
            formats=("npz",),
            executor=pool,
        )
    assert not (tmp_path / "out").exists()
    assert not list(tmp_path.glob(".out.*"))
