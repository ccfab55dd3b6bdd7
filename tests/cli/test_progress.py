"""Progress of long commands: the estimate of the time left, plain lines in a log, a rich bar
with an ETA on a terminal that gives the cursor back, and `verify` and `simulate` reporting
through it."""

from __future__ import annotations

import io
import re
from pathlib import Path

import pytest

from ecssgyro.cli._progress import Progress, duration_text, remaining
from ecssgyro.cli.app import main
from tests.conftest import SPECS
from tests.verify.test_engine import STATIC

HIDE_CURSOR, SHOW_CURSOR = "\x1b[?25l", "\x1b[?25h"


class _Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_the_estimate_is_the_pace_so_far() -> None:
    assert remaining(10.0, 1, 4) == 30.0
    assert remaining(10.0, 0, 4) is None
    assert remaining(10.0, 4, 4) == 0.0
    assert [duration_text(s) for s in (4.6, 59.4, 200, 7260)] == [
        "5 s",
        "59 s",
        "3 min 20 s",
        "2 h 01 min",
    ]


def test_a_log_gets_a_line_per_quarter_with_elapsed_time_and_estimate() -> None:
    clock, stream = _Clock(), io.StringIO()
    progress = Progress(stream, "simulate", "output samples", clock=clock)
    for done in range(1, 9):
        clock.now += 15.0
        progress(done, 8)
    lines = stream.getvalue().splitlines()
    assert lines[0] == ("simulate: 1/8 output samples (12 %), 15 s elapsed, about 1 min 45 s left")
    assert (
        lines[2] == "simulate: 4/8 output samples (50 %), 1 min 00 s elapsed, about 1 min 00 s left"
    )
    assert lines[-1] == "simulate: 8/8 output samples (100 %), 2 min 00 s elapsed"
    assert len(lines) == 5


def test_every_step_and_notes_in_a_log() -> None:
    clock, stream = _Clock(), io.StringIO()
    progress = Progress(stream, "verify", "analyses", every_step=True, clock=clock)
    clock.now += 2.0
    progress(1, 3, "noise a.npz")
    progress.note("noise a.npz: problem: no valid sample")
    progress(2, 3, "noise b.npz")
    lines = stream.getvalue().splitlines()
    assert lines == [
        "verify: 1/3 analyses (33 %) noise a.npz, 2 s elapsed, about 4 s left",
        "noise a.npz: problem: no valid sample",
        "verify: 2/3 analyses (66 %) noise b.npz, 2 s elapsed, about 1 s left",
    ]


def test_a_terminal_gets_a_bar_with_eta_that_gives_the_cursor_back() -> None:
    clock, terminal = _Clock(), _Terminal()
    progress = Progress(terminal, "simulate", "output samples", clock=clock)
    clock.now += 30.0
    progress(1, 4)
    drawn = terminal.getvalue()
    assert HIDE_CURSOR in drawn and SHOW_CURSOR not in drawn
    plain = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", drawn)
    assert "simulate:" in plain and "1/4" in plain and "25%" in plain
    assert "30 s, ETA 1 min 30 s" in plain  # three steps left at 30 s a step
    progress.note("a line above the bar")
    progress(4, 4)
    assert SHOW_CURSOR in terminal.getvalue()
    assert "a line above the bar" in terminal.getvalue()


def test_a_with_block_closes_a_bar_left_half_way() -> None:
    terminal = _Terminal()
    with pytest.raises(RuntimeError), Progress(terminal, "verify", "analyses") as progress:
        progress(1, 10)
        raise RuntimeError("stopped")
    assert SHOW_CURSOR in terminal.getvalue()


def test_verify_prints_each_analysis_with_an_estimate(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    profile = tmp_path / "static.yaml"
    profile.write_text(STATIC, encoding="utf-8")
    campaign = tmp_path / "campaign"
    model = str(SPECS / "fmm" / "astrix120-fog.yaml")
    code = main(["simulate", model, "-p", str(profile), "-o", str(campaign), "--format", "npz"])
    assert code == 0
    capsys.readouterr()
    spec = str(SPECS / "fog-geo-3axis.yaml")
    results = str(tmp_path / "results.json")
    main(
        ["verify", spec, str(campaign / "campaign.yaml"), "-o", results, "--only", "GYR-NOISE-050"]
    )
    lines = capsys.readouterr().err.splitlines()
    steps = [line for line in lines if line.startswith("verify: ")]
    assert steps, lines
    assert re.fullmatch(
        r"verify: 1/\d+ analyses \(\d+ %\) \S+ \S+\.npz, \d+ s elapsed(, about .* left)?",
        steps[0],
    ), steps[0]
    assert "(100 %)" in steps[-1] and "left" not in steps[-1]
    main(
        [
            "verify",
            spec,
            str(campaign / "campaign.yaml"),
            "-o",
            results,
            "--force",
            "-q",
            "--only",
            "GYR-NOISE-050",
        ]
    )
    assert "verify: " not in capsys.readouterr().err
