"""The README's tour runs exactly as written: each `$` command and the output shown under it."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from tests.conftest import ROOT

BLOCK = re.compile(r"```console\n(.*?)```", re.S)


def tour_steps() -> list[tuple[str, list[str]]]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    steps: list[tuple[str, list[str]]] = []
    for block in BLOCK.findall(text):
        for line in block.splitlines():
            if line.startswith("$ "):
                steps.append((line[2:], []))
            elif steps:
                steps[-1][1].append(line)
    return steps


def test_readme_tour_runs_as_written(tmp_path: Path) -> None:
    shutil.copytree(ROOT / "specs", tmp_path / "specs")
    environment = {
        **os.environ,
        "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}",
    }
    steps = tour_steps()
    assert len(steps) >= 6
    for command, expected in steps:
        if command.startswith(". .venv/bin/activate"):
            continue  # the test already runs inside the project's environment
        done = subprocess.run(
            command, shell=True, cwd=tmp_path, env=environment, capture_output=True, text=True
        )
        shown = (done.stdout + done.stderr).splitlines()
        assert shown == expected, f"`{command}` printed:\n" + "\n".join(shown)
