"""The whole ``ecssgyro noise`` run on a ``.npy`` record beside allantools' bare ``oadev`` call.

One record (default 2e7 samples at 1 kHz in deg/h: white angle noise, ARW, 1/f flicker,
rate random walk and a bias, as `bench_noise_day.py` writes it) is timed three ways,
interleaved in one run so that the load of the machine falls on all of them alike:

- the console command, a fresh process from interpreter start to exit (imports, unit
  registry, reading, the analysis, JSON out): ``ecssgyro noise day.npy --sample-rate 1000Hz
  --unit deg/h --format json``;
- with ``--baseline DIR``, the same command from another source tree (for instance main
  before a change: ``git archive main | tar -x -C /tmp/base``), run with this interpreter;
- allantools' ``oadev`` on the same data and the same taus, in this process, the data
  already loaded and the module already imported: only the call is timed.

The deviations of both tools are compared (relative difference below 1e-9), and the
baseline's JSON must equal this tree's byte for byte.

    .venv/bin/python benchmarks/bench_noise_cli.py [--samples 20000000] [--repeat 3]
        [--baseline /tmp/base]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from bench_noise_day import write_record

ROOT = Path(__file__).resolve().parents[1]
RATE_HZ = 1000.0


def cli_command(record: Path) -> list[str]:
    """The noise command as a user types it, after the interpreter that runs it."""
    return [
        "noise",
        str(record),
        "--sample-rate",
        f"{RATE_HZ:g}Hz",
        "--unit",
        "deg/h",
        "--format",
        "json",
    ]


def run_cli(arguments: list[str], source: Path | None) -> tuple[float, float, str]:
    """Wall and CPU time (user + system, every thread) of one fresh ecssgyro process, and
    its standard output."""
    env = dict(os.environ)
    if source is None:
        command = [sys.executable, "-m", "ecssgyro", *arguments]
    else:
        env.update(PYTHONPATH=str(source))
        entry = "import sys; from ecssgyro.cli.app import main; sys.exit(main())"
        command = [sys.executable, "-c", entry, *arguments]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(
        command, cwd=source or ROOT, env=env, capture_output=True, text=True, check=True
    )
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, done.stdout


def _runs(times: list[float]) -> str:
    return ", ".join(f"{t:.2f}" for t in times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=20_000_000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--baseline", type=Path, help="Another ecssgyro tree to compare.")
    parser.add_argument("--keep", action="store_true", help="Keep the record.")
    options = parser.parse_args()
    import allantools

    workdir = Path(tempfile.mkdtemp(prefix="ecssgyro-noise-cli-"))
    record = workdir / "record.npy"
    write_record(record, options.samples, 1.0 / RATE_HZ)
    rate = np.load(record)
    arguments = cli_command(record)
    baseline = options.baseline.resolve() if options.baseline else None

    wall: dict[str, list[float]] = {"ours": [], "before": [], "peer": []}
    cpu: dict[str, list[float]] = {"ours": [], "before": [], "peer": []}
    output = ""
    for _ in range(options.repeat):
        seconds, used, output = run_cli(arguments, None)
        wall["ours"].append(seconds)
        cpu["ours"].append(used)
        if baseline is not None:
            seconds, used, old_output = run_cli(arguments, baseline)
            wall["before"].append(seconds)
            cpu["before"].append(used)
            if old_output != output:
                raise SystemExit("the baseline's JSON differs from this tree's")
        taus = np.asarray(json.loads(output)["tau_s"])
        start, used = time.perf_counter(), time.process_time()
        _, devs, _, _ = allantools.oadev(rate, rate=RATE_HZ, data_type="freq", taus=taus)
        wall["peer"].append(time.perf_counter() - start)
        cpu["peer"].append(time.process_time() - used)
    document = json.loads(output)
    worst = float(np.max(np.abs(np.asarray(document["adev"]) / devs - 1.0)))
    if worst > 1e-9:
        raise SystemExit(f"ecssgyro and allantools differ by {worst:.1e}")

    print(
        f"{options.samples} samples at {RATE_HZ:g} Hz, {taus.size} taus, best of {options.repeat}"
    )
    print("| | wall, best | wall runs | CPU, best | allantools / this: wall | CPU |")
    print("|---|---|---|---|---|---|")
    rows = [("peer", "allantools `oadev` call (data loaded)"), ("ours", "`ecssgyro noise` run")]
    if baseline is not None:
        rows.append(("before", f"`ecssgyro noise` of {baseline}"))
    for key, label in rows:
        best_wall, best_cpu = min(wall[key]), min(cpu[key])
        print(
            f"| {label} | {best_wall:.2f} s | {_runs(wall[key])} | {best_cpu:.2f} s |"
            f" {min(wall['peer']) / best_wall:.1f}x | {min(cpu['peer']) / best_cpu:.1f}x |"
        )
    if baseline is not None:
        print(
            f"baseline / this: wall {min(wall['before']) / min(wall['ours']):.2f}x,"
            f" CPU {min(cpu['before']) / min(cpu['ours']):.2f}x; the JSON outputs are identical"
        )
    print(f"largest relative difference of the deviations: {worst:.1e}")
    if options.keep:
        print(f"record kept in {workdir}")
    else:
        shutil.rmtree(workdir)


if __name__ == "__main__":
    main()
