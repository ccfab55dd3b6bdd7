"""Shell completion as bash runs it: the script `--show-completion` prints (and the one
`--install-completion` writes) is sourced in a real bash, and its completion function is
called the way bash calls it on a Tab, with COMP_WORDS and COMP_CWORD."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ECSSGYRO = Path(sys.executable).parent / "ecssgyro"


def _bash() -> str:
    found = shutil.which("bash")
    if found is None:
        pytest.skip("bash missing: apt-get install bash")
    if not ECSSGYRO.exists():
        pytest.skip(f"the ecssgyro console script is not installed beside {sys.executable}")
    return found


def _environment(home: Path) -> dict[str, str]:
    environment = {key: value for key, value in os.environ.items() if "COMPLETE" not in key}
    environment |= {"HOME": str(home), "PATH": f"{ECSSGYRO.parent}{os.pathsep}{os.environ['PATH']}"}
    return environment


def _in_bash(bash: str, command: str, home: Path) -> subprocess.CompletedProcess[str]:
    """`command` run by bash as its child (not exec'd), so that the shell is detected."""
    return subprocess.run(
        [bash, "-c", f"{command}; exit $?"],
        env=_environment(home),
        capture_output=True,
        text=True,
        timeout=60,
    )


def _complete(bash: str, script: Path, home: Path, *words: str) -> list[str]:
    """What bash offers after `words` (the last one is the word being completed)."""
    quoted = " ".join(f"'{word}'" for word in words)
    program = (
        f"source '{script}'\n"
        f"COMP_WORDS=({quoted}); COMP_CWORD={len(words) - 1}\n"
        "_ecssgyro_completion ecssgyro\n"
        'printf "%s\\n" "${COMPREPLY[@]}"\n'
    )
    done = subprocess.run(
        [bash, "-c", program], env=_environment(home), capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 0, done.stderr
    return [line for line in done.stdout.splitlines() if line]


def test_show_completion_prints_a_script_bash_completes_with(tmp_path: Path) -> None:
    bash = _bash()
    shown = _in_bash(bash, "ecssgyro --show-completion", tmp_path)
    assert shown.returncode == 0, shown.stderr
    assert "complete -o default -F _ecssgyro_completion ecssgyro" in shown.stdout
    script = tmp_path / "ecssgyro.sh"
    script.write_text(shown.stdout, encoding="utf-8")
    assert _complete(bash, script, tmp_path, "ecssgyro", "si") == ["simulate"]
    commands = _complete(bash, script, tmp_path, "ecssgyro", "")
    assert {"check", "simulate", "verify", "report"} <= set(commands)
    assert "--seed" in _complete(bash, script, tmp_path, "ecssgyro", "simulate", "--se")
    assert _complete(bash, script, tmp_path, "ecssgyro", "verify", "--jo") == ["--jobs"]
    # the packaged FMM examples complete by name, wherever the wheel put them
    assert _complete(bash, script, tmp_path, "ecssgyro", "simulate", "astr") == ["astrix120-fog"]
    profiles = _complete(
        bash, script, tmp_path, "ecssgyro", "simulate", "x", "-p", "geo-qualification/static"
    )
    assert profiles == ["geo-qualification/static-28h"]


def test_install_completion_writes_the_script_and_sources_it_from_bashrc(tmp_path: Path) -> None:
    bash = _bash()
    installed = _in_bash(bash, "ecssgyro --install-completion", tmp_path)
    assert installed.returncode == 0, installed.stderr
    assert "bash completion installed" in installed.stdout
    script = tmp_path / ".bash_completions" / "ecssgyro.sh"
    assert f"source '{script}'" in (tmp_path / ".bashrc").read_text(encoding="utf-8")
    assert _complete(bash, script, tmp_path, "ecssgyro", "dat") == ["datasheet"]
