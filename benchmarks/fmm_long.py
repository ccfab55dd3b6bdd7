"""Time a long FMM record end to end: generated and written (NPZ) in chunks.

Run: ``.venv/bin/python benchmarks/fmm_long.py [HOURS] [RATE_HZ] [OVERSAMPLING]``
(default 24 h at 1000 Hz, oversampling 1): one axis with every noise term, raw path.
Prints wall and CPU seconds and the peak resident memory (which counts the written file's
pages while they are mapped), and the SHA-256 of the record (seed 0).

With ``--baseline DIR`` (another source tree, e.g. ``git archive main | tar -x -C DIR``)
the same record is made by both trees, each in a fresh process, alternating ``--repeat``
times, and the two records must be the same file byte for byte.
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
from typing import Any

MODEL = (
    "name: long record\n"
    "axes: [{{name: Z, direction: [0, 0, 1]}}]\n"
    "input_range: 20 deg/s\n"
    "output: {{sample_rate: {rate} Hz, angle_lsb: 0.01 arcsec, oversampling: {oversampling}}}\n"
    "anti_aliasing: {{enabled: false}}\n"
    "noise: {{arw: 0.002 deg/sqrt(h), awn: 0.01 arcsec, bias_instability: 0.0015 deg/h,"
    " rrw: 0.0005 deg/h/sqrt(h), rate_ramp: 0.0001 deg/h/h}}\n"
)


def run_once(hours: float, rate: float, oversampling: int) -> dict[str, float | str | int]:
    """One record in this process: wall, CPU, peak RSS and the record's SHA-256."""
    from ecssgyro.data.digest import sha256_of
    from ecssgyro.sim.run import simulate_campaign

    folder = Path(tempfile.mkdtemp())
    try:
        model = folder / "model.yaml"
        model.write_text(MODEL.format(rate=rate, oversampling=oversampling), encoding="utf-8")
        profile = folder / "profile.yaml"
        profile.write_text(
            "name: static\nrole: static\nsite: {latitude: 45 deg}\n"
            f"segments: [{{kind: static, duration: {hours * 3600.0} s}}]\n",
            encoding="utf-8",
        )
        start, cpu = time.perf_counter(), time.process_time()
        summary = simulate_campaign(model, [profile], folder / "out", formats=("npz",))
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        return {
            "samples": summary.samples,
            "wall": wall,
            "cpu": cpu,
            "peak_mb": peak,
            "sha256": sha256_of(summary.record_files[0]),
        }
    finally:
        shutil.rmtree(folder)


def in_fresh_process(source: Path, hours: float, rate: float, oversampling: int) -> dict[str, Any]:
    """`run_once` in a new interpreter whose ecssgyro comes from `source`."""
    env = dict(os.environ, PYTHONPATH=str(source))
    out = subprocess.run(
        [sys.executable, __file__, str(hours), str(rate), str(oversampling), "--json"],
        cwd=source,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    return dict(json.loads(out.strip().splitlines()[-1]))


def _describe(result: dict[str, Any]) -> str:
    wall, cpu, peak = result["wall"], result["cpu"], result["peak_mb"]
    return f"wall {wall:.1f} s, CPU {cpu:.1f} s, peak RSS {peak:.0f} MB"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("hours", nargs="?", type=float, default=24.0)
    parser.add_argument("rate", nargs="?", type=float, default=1000.0)
    parser.add_argument("oversampling", nargs="?", type=int, default=1)
    parser.add_argument("--baseline", type=Path, help="Another ecssgyro tree to compare.")
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--json", action="store_true", help=argparse.SUPPRESS)
    options = parser.parse_args()
    shape = (options.hours, options.rate, options.oversampling)
    if options.json:
        print(json.dumps(run_once(*shape)))
        return
    if options.baseline is None:
        result = run_once(*shape)
        print(f"{result['samples']} samples ({shape[0]:g} h at {shape[1]:g} Hz, oversampling")
        print(f"{shape[2]}): {_describe(result)}; SHA-256 {result['sha256']}")
        return
    here = Path(__file__).resolve().parents[1]
    runs: dict[str, list[dict[str, Any]]] = {"this": [], "baseline": []}
    for _ in range(options.repeat):
        runs["this"].append(in_fresh_process(here, *shape))
        runs["baseline"].append(in_fresh_process(options.baseline.resolve(), *shape))
    digests = {r["sha256"] for side in runs.values() for r in side}
    if len(digests) != 1:
        raise SystemExit(f"the records differ: {sorted(digests)}")
    print(f"{shape[0]:g} h at {shape[1]:g} Hz, oversampling {shape[2]}; records identical")
    for side, results in runs.items():
        for result in results:
            print(f"  {side:<8} {_describe(result)}")
    best = {side: min(r["cpu"] for r in results) for side, results in runs.items()}
    wall = {side: min(r["wall"] for r in results) for side, results in runs.items()}
    print(
        f"baseline / this: CPU {best['baseline'] / best['this']:.2f}x,"
        f" wall {wall['baseline'] / wall['this']:.2f}x (best of {options.repeat})"
    )


if __name__ == "__main__":
    main()
