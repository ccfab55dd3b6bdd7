"""The FMM examples named instead of given as paths (`ecssgyro simulate astrix120-fog -p
static-1h`): a name that is not a file is the packaged example, an unknown one gets one line
with the names there are; and the same from a wheel installed into a new virtual
environment, run from a folder that holds no example."""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest
import yaml

from ecssgyro.cli.app import main
from ecssgyro.core.resources import example_path, examples
from tests.conftest import ROOT, SPECS
from tests.verify.test_engine import STATIC


def test_each_shipped_example_has_one_kind_and_a_name() -> None:
    models = {example.name for example in examples("model")}
    profiles = {example.name for example in examples("profile")}
    assert models == {"astrix120-fog", "geo-fog-qualification", "stim300-mems"}
    assert {"static-1h", "switch-on-cycles", "geo-qualification/static-28h"} <= profiles
    assert "geo-qualification/switch-on-cycles" in profiles  # same stem, its own name
    assert not models & profiles
    shipped = {p for p in (SPECS / "fmm").rglob("*.yaml")}
    named = {e.path for kind in ("model", "profile", "eol-allowances") for e in examples(kind)}
    assert named == shipped, shipped - named
    for example in examples("profile"):
        assert "segments" in yaml.safe_load(example.path.read_text(encoding="utf-8"))


def test_a_name_is_the_packaged_file_and_a_file_stays_a_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    assert example_path(Path("static-1h"), "profile") == SPECS / "fmm" / "static-1h.yaml"
    assert example_path(Path("static-1h.yaml"), "profile") == SPECS / "fmm" / "static-1h.yaml"
    top, sub = (
        example_path(Path(name), "profile")
        for name in ("switch-on-cycles", "geo-qualification/switch-on-cycles")
    )
    assert top.parent.name == "fmm" and sub.parent.name == "geo-qualification"
    monkeypatch.chdir(tmp_path)
    (tmp_path / "static-1h").write_text(STATIC, encoding="utf-8")
    assert example_path(Path("static-1h"), "profile") == Path("static-1h")  # the user's file


def test_unknown_names_get_one_line_with_the_names(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = str(tmp_path / "c")
    assert main(["simulate", "astrix12-fog", "-p", "static-1h", "-o", out]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith("error: astrix12-fog: no such file, and no packaged FMM model")
    assert "astrix120-fog, geo-fog-qualification, stim300-mems" in err
    assert main(["simulate", "astrix120-fog", "-p", "static-2h", "-o", out]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no packaged input profile" in err
    assert "static-1h" in err and "geo-qualification/NAME (" in err
    assert not (tmp_path / "c").exists()


def test_simulate_a_packaged_model_by_name(tmp_path: Path) -> None:
    profile = tmp_path / "static.yaml"
    profile.write_text(STATIC, encoding="utf-8")
    out = tmp_path / "campaign"
    assert main(["simulate", "astrix120-fog", "-p", str(profile), "-o", str(out), "-q",
                 "--format", "npz"]) == 0  # fmt: skip
    campaign = yaml.safe_load((out / "campaign.yaml").read_text(encoding="utf-8"))
    shipped = yaml.safe_load((SPECS / "fmm" / "astrix120-fog.yaml").read_text(encoding="utf-8"))
    assert [unit["model"] for unit in campaign["units"]] == [shipped["name"]]
    assert "simulate astrix120-fog.yaml " in campaign["generator"]


@pytest.mark.slow
def test_names_resolve_from_an_installed_wheel(tmp_path: Path) -> None:
    """Build the wheel, install it without dependencies into a new virtual environment (which
    borrows this environment's third-party packages through a .pth line, so nothing is
    downloaded and the editable install is not seen), and simulate by names from a folder
    that holds no example."""
    wheels, venv, work = tmp_path / "wheels", tmp_path / "venv", tmp_path / "work"
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q"]
    subprocess.run(
        [*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(wheels), str(ROOT)],
        check=True,
        capture_output=True,
    )
    (wheel,) = wheels.glob("ecssgyro-*.whl")
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    subprocess.run([*pip, "--python", str(python), "install", "--no-deps", str(wheel)],
                   check=True, capture_output=True)  # fmt: skip
    site = subprocess.run(
        [str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        check=True, capture_output=True, text=True,
    ).stdout.strip()  # fmt: skip
    (Path(site) / "borrowed.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    work.mkdir()
    environment = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    run = subprocess.run(
        [str(venv / "bin" / "ecssgyro"), "simulate", "astrix120-fog", "-p", "static-1h",
         "-o", "campaign", "--format", "npz", "-q"],
        cwd=work, env=environment, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr
    assert (work / "campaign" / "campaign.yaml").is_file()
    where = subprocess.run(
        [str(python), "-c", "from ecssgyro.core.resources import example_path as e; "
         "from pathlib import Path; print(e(Path('static-1h'), 'profile'))"],
        cwd=work, env=environment, capture_output=True, text=True, check=True,
    ).stdout.strip()  # fmt: skip
    assert where.startswith(site) and where.endswith("_files/specs/fmm/static-1h.yaml")
    unknown = subprocess.run(
        [str(venv / "bin" / "ecssgyro"), "simulate", "nope", "-p", "static-1h", "-o", "x"],
        cwd=work, env=environment, capture_output=True, text=True,
    )  # fmt: skip
    assert unknown.returncode == 2 and "astrix120-fog, geo-fog-qualification" in unknown.stderr
