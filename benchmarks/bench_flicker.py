"""True 1/f flicker: ecssgyro's streaming cascade against allantools' Kasdin FFT generator.

Each generator makes n samples of flicker rate noise (innovation variance B^2, B = 1) in a
fresh subprocess, which reports its time and the rise of its peak resident set over the
output array; ecssgyro draws in chunks of 2^18 as the FMM does, allantools in one FFT
convolution (``allantools.noise_kasdin.Noise(n, qd, b=-3)``, differenced to rate). Both
are then checked against the flicker floor 0.664 B at a few taus, so the ratio compares
generators that make the same noise.

    .venv/bin/python benchmarks/bench_flicker.py [--samples 4194304 16777216 67108864]
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
from typing import Any

PROBE = r"""
import json, sys, time
import numpy as np
tool, n = sys.argv[1], int(sys.argv[2])
def status(key):
    for line in open("/proc/self/status"):
        if line.startswith(key):
            return int(line.split()[1]) * 1024
from ecssgyro.analysis.allan import allan_deviation
from ecssgyro.sim.noise import FlickerGenerator
FlickerGenerator.for_record(100, 1.0, np.random.default_rng(0)).next(100)  # compile the kernel
import allantools.noise_kasdin
with open("/proc/self/clear_refs", "w") as handle:
    handle.write("5")
base = status("VmRSS:")
start = time.perf_counter()
if tool == "ecssgyro":
    generator = FlickerGenerator.for_record(n, 1.0, np.random.default_rng(1))
    rate = np.empty(n)
    for k in range(0, n, 1 << 18):
        rate[k : k + (1 << 18)] = generator.next(min(1 << 18, n - k))
else:
    np.random.seed(1)
    noise = allantools.noise_kasdin.Noise(n, qd=1.0, b=-3)  # n: a fast FFT length
    noise.generateNoise()
    rate = np.diff(noise.time_series, prepend=0.0)
seconds = time.perf_counter() - start
extra = status("VmHWM:") - base - rate.nbytes
taus = [10, 100, 1000]
adev = allan_deviation(rate, 1.0, factors=np.array(taus)).deviation.tolist()
print(json.dumps({"seconds": seconds, "extra": extra, "adev": adev}))
"""


def run(tool: str, samples: int) -> dict[str, Any]:
    out = subprocess.run(
        [sys.executable, "-c", PROBE, tool, str(samples)],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    return dict(json.loads(out.strip().splitlines()[-1]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, nargs="+", default=[1 << 22, 1 << 24, 1 << 26])
    args = parser.parse_args()
    floor = math.sqrt(2.0 * math.log(2.0) / math.pi)
    print(f"flicker floor 0.664 B = {floor:.4f}; ADEV at tau = 10, 100, 1000 samples")
    for samples in args.samples:
        ours, peer = run("ecssgyro", samples), run("allantools", samples)
        print(
            f"n = {samples:>10}: ecssgyro {ours['seconds']:6.2f} s, "
            f"extra {int(ours['extra']) / 2**20:7.0f} MiB, ADEV {_fmt(ours['adev'])} | "
            f"allantools {peer['seconds']:6.2f} s, extra {int(peer['extra']) / 2**20:7.0f} MiB, "
            f"ADEV {_fmt(peer['adev'])} | speed x{peer['seconds'] / ours['seconds']:.1f}"
        )


def _fmt(values: list[float]) -> str:
    return " ".join(f"{v:.3f}" for v in values)


if __name__ == "__main__":
    main()
