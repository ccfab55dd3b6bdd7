"""What `--scheduler` accepts, and that naming a cluster costs no Dask import."""

from __future__ import annotations

import subprocess
import sys

import pytest

from ecssgyro.core.cluster import ClusterError, Scheduler, parse_scheduler


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("local:2", Scheduler(workers=2)),
        ("tcp://127.0.0.1:8786", Scheduler(address="tcp://127.0.0.1:8786")),
        (" tcp://scheduler.example:8786 ", Scheduler(address="tcp://scheduler.example:8786")),
        ("tls://scheduler:8786", Scheduler(address="tls://scheduler:8786")),
    ],
)
def test_an_address_or_a_local_cluster(text: str, expected: Scheduler) -> None:
    assert parse_scheduler(text) == expected


@pytest.mark.parametrize("text", ["local:0", "local", "8786", "http://host:8786", "tcp://"])
def test_anything_else_is_refused_naming_the_setting(text: str) -> None:
    with pytest.raises(ClusterError) as raised:
        parse_scheduler(text)
    assert raised.value.setting == "scheduler"


def test_the_cluster_module_and_the_verify_command_import_no_dask() -> None:
    probe = (
        "import sys, ecssgyro.core.cluster, ecssgyro.cli.app, ecssgyro.data.readers;"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('dask', 'distributed',"
        " 'fsspec', 's3fs')))"
    )
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
