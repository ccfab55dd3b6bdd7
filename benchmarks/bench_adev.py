"""Overlapping ADEV of 1e7 samples, dense grid (10 per decade up to T/9): ecssgyro vs allantools.

Both run in this one process on the same data and the same taus; the values are compared to
1e-10 and the speed ratio printed. Extra memory is measured in a fresh subprocess per tool as
the rise of the peak resident set (VmHWM, reset after the input exists) over the input array.

    .venv/bin/python benchmarks/bench_adev.py [--samples 10000000] [--repeat 3]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time

import numpy as np

MEMORY_PROBE = r"""
import json, sys, numpy as np
tool, n = sys.argv[1], int(sys.argv[2])
def status(key):
    for line in open("/proc/self/status"):
        if line.startswith(key):
            return int(line.split()[1]) * 1024
from ecssgyro.analysis.allan import allan_deviation, averaging_factors
allan_deviation(np.random.default_rng(0).normal(size=1000), 1.0)  # compile or load the kernels
if tool == "allantools":
    import allantools
rate = np.random.default_rng(1).normal(size=n)
taus = averaging_factors(n + 1, "dense", max_factor=n // 9).astype(float)
with open("/proc/self/clear_refs", "w") as handle:
    handle.write("5")  # reset the peak RSS to the current RSS
base = status("VmRSS:")
if tool == "ecssgyro":
    allan_deviation(rate, 1.0)
else:
    allantools.oadev(rate, rate=1.0, data_type="freq", taus=taus)
print(json.dumps({"extra": status("VmHWM:") - base, "input": rate.nbytes}))
"""


def measure_memory(tool: str, samples: int) -> dict[str, int]:
    out = subprocess.run(
        [sys.executable, "-c", MEMORY_PROBE, tool, str(samples)],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    return dict(json.loads(out.strip().splitlines()[-1]))


def numpy_oadev(rate: np.ndarray, factors: np.ndarray) -> np.ndarray:
    """The plain numpy version (slices and temporaries per tau), for the record of why numba."""
    phase = np.concatenate([[0.0], np.cumsum(rate - rate.mean())])
    out = np.empty(factors.size)
    for k, m in enumerate(factors.tolist()):
        d = phase[2 * m :] - 2.0 * phase[m:-m] + phase[: -2 * m]
        out[k] = np.sqrt(np.dot(d, d) / (2.0 * d.size)) / m
    return out


def _runs(times: list[float]) -> str:
    return ", ".join(f"{t:.3f}" for t in times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--samples", type=int, default=10_000_000)
    parser.add_argument("--repeat", type=int, default=3)
    options = parser.parse_args()

    import allantools

    from ecssgyro.analysis.allan import allan_deviation

    rate = np.random.default_rng(1).normal(size=options.samples) + 7.3e-5
    start = time.perf_counter()
    allan_deviation(rate[:1000], 1.0)
    first_call = time.perf_counter() - start

    ours_times, peer_times, numpy_times = [], [], []
    for _ in range(options.repeat):
        start = time.perf_counter()
        ours = allan_deviation(rate, 1.0)
        ours_times.append(time.perf_counter() - start)
        start = time.perf_counter()
        taus, devs, _, _ = allantools.oadev(rate, rate=1.0, data_type="freq", taus=ours.tau)
        peer_times.append(time.perf_counter() - start)
        start = time.perf_counter()
        plain = numpy_oadev(rate, ours.factor)
        numpy_times.append(time.perf_counter() - start)
    np.testing.assert_array_equal(taus, ours.tau)
    worst = float(np.max(np.abs(ours.deviation / devs - 1.0)))
    assert worst < 1e-10, worst
    assert float(np.max(np.abs(plain / devs - 1.0))) < 1e-10

    ours_best, peer_best = min(ours_times), min(peer_times)
    print(
        f"samples {options.samples}, {ours.tau.size} taus"
        f" from {ours.tau[0]:g} to {ours.tau[-1]:g} s"
    )
    print(f"kernel load/compile (first call, small input): {first_call:.2f} s")
    print(f"ecssgyro   oadev: best {ours_best:.3f} s  (runs: {_runs(ours_times)})")
    print(f"allantools oadev: best {peer_best:.3f} s  (runs: {_runs(peer_times)})")
    print(f"numpy slicing    : best {min(numpy_times):.3f} s  (runs: {_runs(numpy_times)})")
    print(f"speed ratio (allantools / numpy slicing): {peer_best / min(numpy_times):.1f}x")
    print(
        f"speed ratio (allantools / ecssgyro, best of {options.repeat}):"
        f" {peer_best / ours_best:.1f}x"
    )
    print(f"largest relative difference of the deviations: {worst:.1e}")
    for tool in ("ecssgyro", "allantools"):
        memory = measure_memory(tool, options.samples)
        print(
            f"{tool:<10} extra peak memory: {memory['extra'] / 2**20:.0f} MiB"
            f" = {memory['extra'] / memory['input']:.2f} x the input"
            f" ({memory['input'] / 2**20:.0f} MiB)"
        )


if __name__ == "__main__":
    main()
