"""A tiny campaign, Dask schedulers and workers, and an S3 server, all on this machine.

Every server here is a process the test starts on 127.0.0.1 and ends by its own pid. A
client a machine lacks (dask's command line, moto's server) skips the tests that need it,
saying what to install.
"""

from __future__ import annotations

import os
import re
import shutil
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from ecssgyro.sim.run import simulate_campaign
from tests.conftest import ROOT

FMM = ROOT / "specs" / "fmm"
BIN = Path(sys.executable).parent
ECSSGYRO = BIN / "ecssgyro"

STATIC = """\
name: static
role: static
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 3600 s}
"""

SPEC = """\
ecssgyro: 1
document: {id: TEST-CLUSTER, issue: "1"}
defaults: {performance_type: max, statistical_interpretation: temporal, verification: [test]}
requirements:
  - {id: ARW, metric: noise.arw, limit: 0.01 deg/sqrt(h)}
  - {id: BS, metric: bias.stability, limit: 0.05 deg/h, period: 100 s}
"""

#: What a server started here may take to answer, s.
START_TIMEOUT = 60.0


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def wait_for_port(port: int, process: subprocess.Popen[bytes], what: str) -> None:
    deadline = time.monotonic() + START_TIMEOUT
    while time.monotonic() < deadline:
        if process.poll() is not None:
            pytest.fail(f"{what} ended before it listened (exit {process.returncode})")
        with socket.socket() as probe:
            if probe.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.2)
    pytest.fail(f"{what} did not listen on port {port} within {START_TIMEOUT:g} s")


def tool(name: str, package: str) -> Path:
    """A console script of the test environment, or a skip naming what to install."""
    path = BIN / name
    if not path.exists() and shutil.which(name) is None:
        pytest.skip(f"{name} is not installed: pip install '{package}' (make installs it)")
    return path if path.exists() else Path(str(shutil.which(name)))


def logged(command: list[str], log: Path) -> subprocess.Popen[bytes]:
    """A server process started here, its output in `log`."""
    with log.open("wb") as handle:
        return subprocess.Popen(command, stdout=handle, stderr=subprocess.STDOUT)


def stop(process: subprocess.Popen[bytes]) -> None:
    """End a process this test started, by its pid."""
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(timeout=20)


@dataclass(frozen=True)
class Tiny:
    """The tiny campaign, its spec, and the results of a local run (no cluster)."""

    campaign: Path
    spec: Path
    results: bytes


def run_verify(
    spec: Path, campaign: Path, output: Path, *extra: str, env: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(ECSSGYRO), "verify", str(spec), str(campaign), "-o", str(output), "-q", *extra],
        capture_output=True,
        text=True,
        timeout=600,
        env=env,
    )


@pytest.fixture(scope="session")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> Tiny:
    """Three units of the Astrix 120 through an hour at rest: 18 small records (NPZ)."""
    folder = tmp_path_factory.mktemp("tiny")
    profile = folder / "static.yaml"
    profile.write_text(STATIC, encoding="utf-8")
    simulate_campaign(
        FMM / "astrix120-fog.yaml", [profile], folder / "out", units=3, seed=4, formats=("npz",)
    )
    spec = folder / "spec.yaml"
    spec.write_text(SPEC, encoding="utf-8")
    campaign = folder / "out" / "campaign.yaml"
    done = run_verify(spec, campaign, folder / "local.json")
    assert done.returncode in (0, 1), done.stderr
    return Tiny(campaign, spec, (folder / "local.json").read_bytes())


@dataclass(frozen=True)
class DaskProcesses:
    """A `dask scheduler` and a `dask worker` (nanny) process of two workers."""

    address: str
    scheduler: subprocess.Popen[bytes]
    workers: subprocess.Popen[bytes]

    def worker_pids(self) -> dict[str, int]:
        from distributed import Client

        with Client(self.address, timeout=30) as client:
            return dict(client.run(os.getpid))


def start_dask(folder: Path, workers: int = 2) -> DaskProcesses:
    dask = tool("dask", "dask[distributed]")
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    scheduler = logged(
        [str(dask), "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
        folder / "scheduler.log",
    )
    wait_for_port(port, scheduler, "dask scheduler")
    nanny = logged(
        [
            str(dask),
            "worker",
            address,
            "--nworkers",
            str(workers),
            "--nthreads",
            "1",
            "--no-dashboard",
            "--death-timeout",
            "60",
            "--local-directory",
            str(folder),
        ],
        folder / "workers.log",
    )
    processes = DaskProcesses(address, scheduler, nanny)
    from distributed import Client

    with Client(address, timeout=30) as client:
        client.wait_for_workers(workers, timeout=START_TIMEOUT)
    return processes


@pytest.fixture(scope="module")
def dask_processes(tmp_path_factory: pytest.TempPathFactory) -> Iterator[DaskProcesses]:
    processes = start_dask(tmp_path_factory.mktemp("dask"))
    try:
        yield processes
    finally:
        stop(processes.workers)
        stop(processes.scheduler)


@dataclass(frozen=True)
class S3:
    """moto's S3 server on 127.0.0.1, and the environment that points fsspec at it."""

    endpoint: str
    env: dict[str, str]

    def storage(self) -> Any:
        import s3fs

        return s3fs.S3FileSystem(
            endpoint_url=self.endpoint, key="testing", secret="testing", use_listings_cache=False
        )


@pytest.fixture(scope="session")
def s3_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[S3]:
    server = tool("moto_server", "moto[server]")
    pytest.importorskip("s3fs", reason="s3fs is not installed: pip install s3fs")
    port = free_port()
    process = logged(
        [str(server), "-H", "127.0.0.1", "-p", str(port)],
        tmp_path_factory.mktemp("moto") / "moto.log",
    )
    try:
        wait_for_port(port, process, "moto_server")
        endpoint = f"http://127.0.0.1:{port}"
        env = dict(os.environ)
        env.update(
            {
                "FSSPEC_S3_ENDPOINT_URL": endpoint,
                "AWS_ACCESS_KEY_ID": "testing",
                "AWS_SECRET_ACCESS_KEY": "testing",
                "AWS_DEFAULT_REGION": "us-east-1",
            }
        )
        yield S3(endpoint, env)
    finally:
        stop(process)


def to_urls(campaign: Path, prefix: str, target: Path) -> Path:
    """A copy of the campaign file whose records are named `prefix` + their relative path."""
    text = campaign.read_text(encoding="utf-8")
    text = re.sub(r"file: (records/\S+)", lambda m: f"file: {prefix}{m.group(1)}", text)
    target.mkdir(parents=True, exist_ok=True)
    (target / "campaign.yaml").write_text(text, encoding="utf-8")
    return target / "campaign.yaml"
