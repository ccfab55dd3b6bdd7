"""Time a long FMM record end to end: generated and written (NPZ) in chunks.

Run: ``.venv/bin/python benchmarks/fmm_long.py [HOURS] [RATE_HZ] [OVERSAMPLING]``
(default 24 h at 1000 Hz, oversampling 1): one axis with every noise term, raw path.
Prints wall and CPU seconds and the peak resident memory (which counts the written file's
pages while they are mapped).
"""

from __future__ import annotations

import resource
import shutil
import sys
import tempfile
import time
from pathlib import Path

from ecssgyro.sim.run import simulate_campaign


def main(hours: float = 24.0, rate: float = 1000.0, oversampling: int = 1) -> None:
    folder = Path(tempfile.mkdtemp())
    try:
        model = folder / "model.yaml"
        model.write_text(
            "name: long record\n"
            "axes: [{name: Z, direction: [0, 0, 1]}]\n"
            "input_range: 20 deg/s\n"
            f"output: {{sample_rate: {rate} Hz, angle_lsb: 0.01 arcsec, "
            f"oversampling: {oversampling}}}\n"
            "anti_aliasing: {enabled: false}\n"
            "noise: {arw: 0.002 deg/sqrt(h), awn: 0.01 arcsec, bias_instability: 0.0015 deg/h,"
            " rrw: 0.0005 deg/h/sqrt(h), rate_ramp: 0.0001 deg/h/h}\n",
            encoding="utf-8",
        )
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
        print(
            f"{summary.samples} samples ({hours:g} h at {rate:g} Hz, oversampling "
            f"{oversampling}): wall {wall:.1f} s, CPU {cpu:.1f} s, peak RSS {peak:.0f} MB"
        )
    finally:
        shutil.rmtree(folder)


if __name__ == "__main__":
    args = sys.argv[1:]
    main(
        float(args[0]) if args else 24.0,
        float(args[1]) if len(args) > 1 else 1000.0,
        int(args[2]) if len(args) > 2 else 1,
    )
