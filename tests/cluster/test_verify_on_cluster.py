"""verify --scheduler: the same results.json bytes on a LocalCluster, on a scheduler's
address, and with a worker killed mid-run; one clear error for a scheduler that is not there
or that goes away, within bounded time."""

from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

import pytest

from tests.cluster.conftest import (
    ECSSGYRO,
    DaskProcesses,
    Tiny,
    free_port,
    run_verify,
    start_dask,
    stop,
)


def _verify_in_background(tiny: Tiny, output: Path, address: str) -> subprocess.Popen[str]:
    """`verify --scheduler` running, its progress lines readable on stderr."""
    return subprocess.Popen(
        [
            str(ECSSGYRO),
            "verify",
            str(tiny.spec),
            str(tiny.campaign),
            "-o",
            str(output),
            "--scheduler",
            address,
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )


def test_a_two_worker_local_cluster_gives_the_local_results_byte_for_byte(
    tiny: Tiny, tmp_path: Path
) -> None:
    output = tmp_path / "results.json"
    done = run_verify(tiny.spec, tiny.campaign, output, "--scheduler", "local:2")
    assert done.returncode in (0, 1), done.stderr
    assert output.read_bytes() == tiny.results


@pytest.mark.slow  # the killed-worker test below runs on the address too
def test_a_scheduler_address_gives_the_local_results_byte_for_byte(
    tiny: Tiny, dask_processes: DaskProcesses, tmp_path: Path
) -> None:
    output = tmp_path / "results.json"
    done = run_verify(tiny.spec, tiny.campaign, output, "--scheduler", dask_processes.address)
    assert done.returncode in (0, 1), done.stderr
    assert output.read_bytes() == tiny.results


def test_a_worker_killed_mid_run_has_its_tasks_rerun_and_the_results_are_the_same(
    tiny: Tiny, dask_processes: DaskProcesses, tmp_path: Path
) -> None:
    before = dask_processes.worker_pids()
    victim = sorted(before.values())[0]
    output = tmp_path / "results.json"
    with _verify_in_background(tiny, output, dask_processes.address) as run:
        assert run.stderr is not None
        first = run.stderr.readline()  # the first analysis is back: the run is under way
        assert first.startswith("verify: 1/"), first
        killed_mid_run = run.poll() is None
        os.kill(victim, signal.SIGKILL)
        rest = run.stderr.read()
        assert run.wait(timeout=300) in (0, 1), rest
    assert killed_mid_run, "the run ended before the worker could be killed"
    assert output.read_bytes() == tiny.results
    deadline = time.monotonic() + 60
    while victim in dask_processes.worker_pids().values():  # the nanny restarts it
        assert time.monotonic() < deadline, "the killed worker is still listed"
        time.sleep(0.5)


def test_no_scheduler_at_the_address_is_one_error_within_the_connect_timeout(
    tiny: Tiny, tmp_path: Path
) -> None:
    address = f"tcp://127.0.0.1:{free_port()}"
    output = tmp_path / "results.json"
    start = time.monotonic()
    done = run_verify(tiny.spec, tiny.campaign, output, "--scheduler", address)
    assert time.monotonic() - start < 60
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert lines == [lines[0]] and f"cannot reach the Dask scheduler at {address}" in lines[0]
    assert "Traceback" not in done.stderr
    assert not output.exists()


@pytest.mark.parametrize("text", ["tcp:/host", "local:0", "host:8786"])
def test_a_scheduler_that_is_not_an_address_is_a_usage_line(
    tiny: Tiny, tmp_path: Path, text: str
) -> None:
    done = run_verify(tiny.spec, tiny.campaign, tmp_path / "r.json", "--scheduler", text)
    assert done.returncode == 2
    assert done.stderr.startswith("error: ") and "--scheduler" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


@pytest.mark.slow
def test_the_scheduler_gone_mid_run_is_one_error_in_bounded_time_and_nothing_written(
    tiny: Tiny, tmp_path: Path
) -> None:
    processes = start_dask(tmp_path)
    try:
        output = tmp_path / "results.json"
        with _verify_in_background(tiny, output, processes.address) as run:
            assert run.stderr is not None
            first = run.stderr.readline()
            assert first.startswith("verify: 1/"), first
            os.kill(processes.scheduler.pid, signal.SIGKILL)
            gone = time.monotonic()
            rest = run.stderr.read()
            assert run.wait(timeout=120) == 2
        assert time.monotonic() - gone < 60
        errors = [line for line in rest.splitlines() if not line.startswith("[")]
        assert len(errors) == 1 and "lost the Dask scheduler" in errors[0], rest
        assert not output.exists()
    finally:
        stop(processes.workers)
        stop(processes.scheduler)
