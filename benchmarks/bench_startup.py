"""Time how fast `ecssgyro --help`, `ecssgyro COMMAND --help` and `ecssgyro check` answer.

Side by side in one run: the interpreter alone, the import of typer (the floor every typer
command pays), check-jsonschema's --help (a click command line from the same environment)
and ecssgyro; with ``--baseline DIR`` also the ecssgyro of another source tree (run with this
interpreter, its folder first on PYTHONPATH), for a before/after ratio. Each command runs in
a fresh process, best of `--runs`.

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


def best_of(command: list[str], runs: int, source: Path | None = None) -> tuple[float, list[float]]:
    """Best and all wall times; `source` puts another ecssgyro tree first on the path."""
    env = dict(os.environ)
    if source is not None:
        env.update(PYTHONPATH=str(source), PYTHONDONTWRITEBYTECODE="1")
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, cwd=source or ROOT, stdout=subprocess.DEVNULL, env=env, check=True)
        times.append(time.perf_counter() - start)
    return min(times), times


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
    for label, command in cases:
        best, times = best_of(command, args.runs)
        if label.endswith("(floor)"):
            floor = best
        ratio = f"{best / floor:.2f}" if floor else "-"
        runs = ", ".join(f"{t:.2f}" for t in times)
        row = f"| {label} | {best:.3f} s | {runs} | {ratio} |"
        if args.baseline and label.startswith("ecssgyro"):
            entry = [sys.executable, "-c", "import sys; from ecssgyro.cli.app import main; main()"]
            before, _ = best_of(entry + command[3:], args.runs, args.baseline.resolve())
            row += f" {before:.3f} s | {before / best:.1f}x |"
        elif args.baseline:
            row += " | |"
        print(row, flush=True)


if __name__ == "__main__":
    main()
