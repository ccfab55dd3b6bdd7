"""One day at 1 kHz (8.64e7 samples, .npy in deg/h): the whole ``ecssgyro noise`` run.

Writes the record once (chunk by chunk, white angle noise + ARW + 1/f flicker from the FMM's
streaming generator + rate random walk + a bias),
then runs the console script under ``/usr/bin/time -v`` and reports wall time and peak
resident memory of that process.

    .venv/bin/python benchmarks/bench_noise_day.py [--samples 86400000] [--keep]
"""

from __future__ import annotations

import argparse
import math
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from ecssgyro.sim.noise import FlickerGenerator

DEG_H = math.pi / 180 / 3600
FLICKER_B = 0.02 * DEG_H


def write_record(path: Path, samples: int, dt: float) -> None:
    """ARW 0.005 deg/sqrt(h), white angle 0.05 arcsec, flicker B 0.02 deg/h,
    RRW 0.001 deg/h/sqrt(h), bias 10 deg/h."""
    arw = 0.005 * DEG_H * 60
    angle_white = 0.05 * math.pi / 180 / 3600
    rrw = 0.001 * DEG_H / 60
    out = np.lib.format.open_memmap(path, mode="w+", dtype=np.float64, shape=(samples,))
    rng = np.random.default_rng(86400)
    flicker = FlickerGenerator.for_record(samples, FLICKER_B, np.random.default_rng(1))
    walk, previous_angle = 0.0, rng.normal(0.0, angle_white)
    chunk = 5_000_000
    for begin in range(0, samples, chunk):
        n = min(chunk, samples - begin)
        angles = rng.normal(0.0, angle_white, n)
        quantised = np.diff(np.concatenate([[previous_angle], angles])) / dt
        previous_angle = angles[-1]
        steps = np.cumsum(rng.normal(0.0, rrw * math.sqrt(dt), n)) + walk
        walk = steps[-1]
        rate = 10.0 * DEG_H + rng.normal(0.0, arw / math.sqrt(dt), n) + quantised + steps
        rate += flicker.next(n)
        out[begin : begin + n] = rate / DEG_H
    out.flush()
    del out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--samples", type=int, default=86_400_000)
    parser.add_argument("--keep", action="store_true", help="keep the record and outputs")
    options = parser.parse_args()
    workdir = Path(tempfile.mkdtemp(prefix="ecssgyro-day-"))
    record = workdir / "day.npy"
    start = time.perf_counter()
    write_record(record, options.samples, 1e-3)
    print(
        f"wrote {record} ({record.stat().st_size / 2**20:.0f} MiB)"
        f" in {time.perf_counter() - start:.1f} s"
    )

    script = Path(sys.executable).with_name("ecssgyro")
    command = [
        str(script),
        "noise",
        str(record),
        "--sample-rate",
        "1000Hz",
        "--unit",
        "deg/h",
        "--format",
        "json",
        "--plot",
        str(workdir / "day.png"),
    ]
    timer = shutil.which("time") and Path("/usr/bin/time")
    wrapped = [str(timer), "-v", *command] if timer and timer.exists() else command
    start = time.perf_counter()
    run = subprocess.run(wrapped, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if run.returncode != 0:
        print(run.stderr)
        raise SystemExit(run.returncode)
    (workdir / "day.json").write_text(run.stdout)
    peak = re.search(r"Maximum resident set size \(kbytes\): (\d+)", run.stderr)
    print("command:", " ".join(command))
    print(f"wall time: {wall:.1f} s")
    if peak:
        kib = int(peak.group(1))
        print(f"peak resident memory: {kib / 2**20:.2f} GiB ({kib / 1024:.0f} MiB)")
    else:
        print("peak resident memory: /usr/bin/time not available")
    if not options.keep:
        shutil.rmtree(workdir)
    else:
        print(f"outputs kept in {workdir}")


if __name__ == "__main__":
    main()
