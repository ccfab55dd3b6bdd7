"""A command loads only what it uses: `check` runs without numerics or report engines."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: Heavy to import; scipy's base package alone is light (pint looks for it), its parts are not.
HEAVY = (
    "scipy.signal",
    "scipy.stats",
    "scipy.optimize",
    "numba",
    "matplotlib",
    "jinja2",
    "openpyxl",
    "typst",
    "h5py",
)

PROBE = f"""
import sys
from ecssgyro.cli.app import main
code = main(sys.argv[1:])
loaded = sorted(set(sys.modules) & set({HEAVY!r}))
print("LOADED", " ".join(loaded), "EXIT", code)
"""


def _loaded(*argv: str) -> tuple[list[str], int]:
    out = subprocess.run(
        [sys.executable, "-c", PROBE, *argv], capture_output=True, text=True, cwd=ROOT, check=True
    ).stdout
    line = next(text for text in out.splitlines() if text.startswith("LOADED"))
    words = line.split()
    return words[1:-2], int(words[-1])


def test_check_loads_no_numerics_or_report_engine() -> None:
    loaded, code = _loaded("check", "specs/fog-geo-3axis.yaml")
    assert code == 0
    assert loaded == []


def test_version_loads_nothing_heavy() -> None:
    loaded, code = _loaded("--version")
    assert (loaded, code) == ([], 0)


def test_help_lists_every_command_in_order() -> None:
    from ecssgyro.cli.commands import COMMANDS

    out = subprocess.run(
        [sys.executable, "-m", "ecssgyro.cli.app", "--help"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=True,
        env={"COLUMNS": "120", "PATH": ""},
    ).stdout
    positions = [out.find(f" {name} ") for name in COMMANDS]
    assert all(p > 0 for p in positions), out
    commands = [
        p for name, p in zip(COMMANDS, positions, strict=True) if name not in ("export", "import")
    ]
    assert commands == sorted(commands)


#: Also kept out of every --help: the unit registry, the spec model, rich's help formatter.
HELP_HEAVY = (*HEAVY, "pint", "numpy", "rich", "ecssgyro.spec.model", "ecssgyro.core.units")

HELP_PROBE = f"""
import sys
from ecssgyro.cli.app import main
code = main(sys.argv[1:])
loaded = sorted(name for name in sys.modules if name.split(".")[0] in {HELP_HEAVY!r}
                or name in {HELP_HEAVY!r})
print("LOADED", " ".join(loaded), "EXIT", code)
"""


def test_every_help_loads_nothing_heavy() -> None:
    """`ecssgyro --help` and each `COMMAND --help` import only the command line itself."""
    from ecssgyro.cli.commands import COMMANDS

    for argv in (["--help"], *([name, "--help"] for name in dict.fromkeys(COMMANDS))):
        out = subprocess.run(
            [sys.executable, "-c", HELP_PROBE, *argv],
            capture_output=True,
            text=True,
            cwd=ROOT,
            check=True,
        ).stdout
        line = next(text for text in out.splitlines() if text.startswith("LOADED"))
        assert line.split()[1:-2] == [], (argv, line)


def test_noise_run_loads_no_statistics_or_campaign_model(tmp_path: Path) -> None:
    """`ecssgyro noise` needs the Allan kernels and a few special functions, not scipy.stats
    (half a second), scipy.signal, the campaign model or matplotlib without --plot."""
    import numpy as np

    record = tmp_path / "rate.npy"
    np.save(record, np.random.default_rng(0).normal(size=20_000))
    argv = ("noise", str(record), "--sample-rate", "10Hz", "--unit", "deg/h", "--format", "json")
    probe = PROBE.replace(repr(HEAVY), repr((*HEAVY, "ecssgyro.data.campaign")))
    out = subprocess.run(
        [sys.executable, "-c", probe, *argv], capture_output=True, text=True, cwd=ROOT, check=True
    ).stdout
    line = next(text for text in out.splitlines() if text.startswith("LOADED"))
    assert line.split()[1:] == ["numba", "scipy.optimize", "EXIT", "0"], line
