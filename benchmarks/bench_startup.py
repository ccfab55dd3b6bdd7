"""Time how fast `ecssgyro --help`, `ecssgyro COMMAND --help` and `ecssgyro check` answer.

Side by side in one run: the interpreter alone, the import of typer (the floor every typer
command pays), check-jsonschema's --help (a click command line from the same environment)
and ecssgyro; with ``--baseline DIR`` also the ecssgyro of another source tree (run with this
interpreter, its folder first on PYTHONPATH), for a before/after ratio, its runs interleaved
with this tree's. Each command runs in a fresh process, best of `--runs`.

    git archive main | tar -x -C /tmp/base
    .venv/bin/python benchmarks/bench_startup.py --runs 5 --baseline /tmp/base
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def one_run(command: list[str], source: Path | None = None) -> float:
    """Wall time of one fresh process; `source` puts another ecssgyro tree first on the path."""
    env = dict(os.environ)
    if source is not None:
        env.update(PYTHONPATH=str(source))
    start = time.perf_counter()
    subprocess.run(command, cwd=source or ROOT, stdout=subprocess.DEVNULL, env=env, check=True)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--baseline", type=Path, help="Another ecssgyro checkout to compare.")
    args = parser.parse_args()
    from ecssgyro.cli.commands import COMMANDS

    ecssgyro = [sys.executable, "-m", "ecssgyro"]
    cases: list[tuple[str, list[str]]] = [
        ("python -c pass", [sys.executable, "-c", "pass"]),
        ("python -c 'import typer' (floor)", [sys.executable, "-c", "import typer"]),
        ("check-jsonschema --help (peer)", [str(BIN / "check-jsonschema"), "--help"]),
        ("ecssgyro --help", [*ecssgyro, "--help"]),
    ]
    cases += [(f"ecssgyro {name} --help", [*ecssgyro, name, "--help"]) for name in COMMANDS]
    cases.append(
        (
            "ecssgyro check specs/fog-geo-3axis.yaml",
            [*ecssgyro, "check", "specs/fog-geo-3axis.yaml"],
        )
    )
    floor = None
    extra = " | baseline | baseline / this" if args.baseline else ""
    print(f"| command | best of {args.runs} | runs | / typer floor{extra} |")
    print("|---|---|---|---|" + ("---|---|" if args.baseline else ""))
    entry = [sys.executable, "-c", "import sys; from ecssgyro.cli.app import main; main()"]
    for label, command in cases:
        compared = args.baseline is not None and label.startswith("ecssgyro")
        times, before = [], []
        for _ in range(args.runs):  # interleaved, so that the load falls on both alike
            times.append(one_run(command))
            if compared:
                before.append(one_run(entry + command[3:], args.baseline.resolve()))
        best = min(times)
        if label.endswith("(floor)"):
            floor = best
        ratio = f"{best / floor:.2f}" if floor else "-"
        runs = ", ".join(f"{t:.2f}" for t in times)
        row = f"| {label} | {best:.3f} s | {runs} | {ratio} |"
        if compared:
            row += f" {min(before):.3f} s | {min(before) / best:.1f}x |"
        elif args.baseline:
            row += " | |"
        print(row, flush=True)


if __name__ == "__main__":
    main()
