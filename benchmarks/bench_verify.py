"""Time `ecssgyro verify` on a large simulated campaign (issue 6 scale target).

The target: 20 units x 10 records of 1e6 samples verify in a few minutes on 2 cores with
--jobs 2. This script simulates such a campaign with the FMM (static records of 1e6 samples
per axis), then times `verify` of the noise and bias requirements with --jobs 1 and --jobs 2
in one run, and prints wall times and the speed-up.

    .venv/bin/python benchmarks/bench_verify.py --units 20 --folder /tmp/bench-verify

The campaign takes about 10 GB of disk at 20 units; --units 4 is a quick look.
"""

from __future__ import annotations

import argparse
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

PROFILE = """\
name: static-{index}
role: static
site: {{name: Toulouse, latitude: 43.56 deg}}
segments:
  - {{kind: static, duration: 100000 s}}
"""

SPEC = """\
ecssgyro: 1
document: {id: BENCH-VERIFY, issue: "1"}
defaults: {performance_type: max, statistical_interpretation: temporal, verification: [test]}
requirements:
  - {id: N, metric: noise.arw, limit: 0.003 deg/sqrt(h)}
  - {id: B, metric: noise.bias-instability, limit: 0.004 deg/h}
  - {id: Q, metric: noise.quantisation, limit: 0.1 arcsec}
  - {id: BIAS, metric: bias.compensated, limit: 0.05 deg/h, observation_time: 1000 s}
"""


def run(command: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(command, check=False, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--units", type=int, default=20)
    parser.add_argument("--profiles", type=int, default=2, help="3 axes x raw/filtered each")
    parser.add_argument("--folder", type=Path, default=Path("/tmp/bench-verify"))
    arguments = parser.parse_args()
    folder: Path = arguments.folder
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    profiles = []
    for index in range(arguments.profiles):
        path = folder / f"static-{index}.yaml"
        path.write_text(PROFILE.format(index=index), encoding="utf-8")
        profiles += ["-p", str(path)]
    spec = folder / "spec.yaml"
    spec.write_text(SPEC, encoding="utf-8")
    ecssgyro = str(Path(sys.executable).parent / "ecssgyro")
    model = str(ROOT / "specs" / "fmm" / "astrix120-fog.yaml")
    simulate = [
        ecssgyro,
        "simulate",
        model,
        *profiles,
        "-n",
        str(arguments.units),
        "--format",
        "npz",
        "-o",
        str(folder / "campaign"),
    ]
    t_sim = run(simulate)
    campaign = folder / "campaign" / "campaign.yaml"
    records = campaign.read_text(encoding="utf-8").count("\n- file: ")
    times = {}
    for jobs in (1, 2):
        out = folder / f"results-{jobs}.json"
        times[jobs] = run(
            [
                ecssgyro,
                "verify",
                str(spec),
                str(campaign),
                "-o",
                str(out),
                "--jobs",
                str(jobs),
                "--quiet",
            ]
        )
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    print(
        f"campaign: {arguments.units} units, {records} records of 1e6 samples; "
        f"simulated in {t_sim:.0f} s"
    )
    print(
        f"verify --jobs 1: {times[1]:.0f} s; --jobs 2: {times[2]:.0f} s; "
        f"speed-up {times[1] / times[2]:.2f}x; peak RSS of a child {peak:.0f} MB"
    )


if __name__ == "__main__":
    main()
