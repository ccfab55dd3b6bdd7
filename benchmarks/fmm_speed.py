"""Time the FMM: one axis with every noise term, N output samples (default 1e6).

Run: ``.venv/bin/python benchmarks/fmm_speed.py [N]``. Prints seconds per run and per
million output samples; the generation is vectorised numpy, one pass, in memory.
"""

from __future__ import annotations

import sys
import time

from ecssgyro.sim.engine import simulate
from ecssgyro.sim.ensemble import draw_unit
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.profiles import Profile


def main(samples: int = 1_000_000) -> None:
    model = GyroModel.model_validate(
        {
            "name": "benchmark",
            "axes": [{"name": "Z", "direction": [0, 0, 1]}],
            "input_range": "20 deg/s",
            "output": {"sample_rate": "100 Hz", "angle_lsb": "0.01 arcsec"},
            "noise": {
                "arw": "0.002 deg/sqrt(h)",
                "awn": "0.01 arcsec",
                "bias_instability": "0.0015 deg/h",
                "rrw": "0.0005 deg/h/sqrt(h)",
                "rate_ramp": "0.0001 deg/h/h",
            },
        }
    )
    profile = Profile.model_validate(
        {
            "name": "static",
            "role": "static",
            "site": {"latitude": "43.56 deg"},
            "segments": [{"kind": "static", "duration": f"{samples / 100.0} s"}],
        }
    )
    unit = draw_unit(model, 1, 0, "nominal")
    simulate(model, profile, unit, 0)  # warm caches
    start, cpu = time.perf_counter(), time.process_time()
    outputs = simulate(model, profile, unit, 0)
    elapsed, cpu = time.perf_counter() - start, time.process_time() - cpu
    n = outputs[0].rate.size
    print(f"{n} samples x {len(outputs)} paths (raw, filtered), oversampling 4")
    print(f"wall {elapsed:.2f} s, CPU {cpu:.2f} s ({cpu / n * 1e6:.2f} s per million samples)")


if __name__ == "__main__":
    main(int(float(sys.argv[1])) if len(sys.argv) > 1 else 1_000_000)
