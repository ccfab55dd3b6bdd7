"""`verify` of a campaign of 500+ records on a Dask LocalCluster of 1 and of 2 workers.

Simulates N units of the Astrix 120 FMM (raw output only, three axes: three records per
unit) through one static profile, then verifies the noise (ARW, through the Allan analysis)
and the compensated bias of every record: in this process (the baseline), on a LocalCluster
of one worker and on one of two, in one run. It prints the wall times and their ratio, the
peak memory of each worker, the CPU seconds per analysed sample on the workers, the bytes
per sample on disk, and checks that the three results.json are the same bytes.

    .venv/bin/python benchmarks/bench_cluster.py --units 168 --seconds 2000 --folder /tmp/bc

The default campaign (168 units, 504 records of 2e4 samples, about 0.6 GB) takes a few
minutes to simulate on 2 cores. The cluster's start-up is timed apart from the run.
"""

from __future__ import annotations

import argparse
import json
import resource
import shutil
import time
from pathlib import Path
from typing import Any

from ecssgyro.core.cluster import Scheduler, cluster_executor
from ecssgyro.sim.run import simulate_campaign
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify

ROOT = Path(__file__).resolve().parents[1]

PROFILE = """\
name: static
role: static
site: {{name: Toulouse, latitude: 43.56 deg}}
segments:
  - {{kind: static, duration: {seconds} s}}
"""

SPEC = """\
ecssgyro: 1
document: {id: BENCH-CLUSTER, issue: "1"}
defaults: {performance_type: max, statistical_interpretation: temporal, verification: [test]}
requirements:
  - {id: N, metric: noise.arw, limit: 0.003 deg/sqrt(h)}
  - {id: BIAS, metric: bias.compensated, limit: 0.05 deg/h, observation_time: 100 s}
"""


def _worker_usage() -> tuple[float, float]:
    """(CPU seconds so far, peak resident MiB) of the process it runs in."""
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024


def _results_text(results: Any) -> str:
    return json.dumps(results.model_dump(mode="json"), indent=1, sort_keys=True) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--units", type=int, default=168)
    parser.add_argument("--seconds", type=int, default=2000, help="record length at 10 Hz")
    parser.add_argument("--folder", type=Path, default=Path("/tmp/bench-cluster"))
    arguments = parser.parse_args()
    folder: Path = arguments.folder
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    model = folder / "astrix120-raw.yaml"
    text = (ROOT / "specs" / "fmm" / "astrix120-fog.yaml").read_text(encoding="utf-8")
    model.write_text(
        text.replace("anti_aliasing:\n  enabled: true", "anti_aliasing:\n  enabled: false"),
        encoding="utf-8",
    )
    profile = folder / "static.yaml"
    profile.write_text(PROFILE.format(seconds=arguments.seconds), encoding="utf-8")
    spec_file = folder / "spec.yaml"
    spec_file.write_text(SPEC, encoding="utf-8")
    start = time.perf_counter()
    summary = simulate_campaign(
        model, [profile], folder / "campaign", units=arguments.units, formats=("npz",), jobs=2
    )
    simulated = time.perf_counter() - start
    campaign = summary.campaign_file
    records = len(summary.record_files)
    samples = summary.samples
    size = sum(path.stat().st_size for path in summary.record_files)
    print(
        f"campaign: {arguments.units} units, {records} records of {samples // records} "
        f"samples ({size / 2**20:.0f} MiB, {size / samples:.1f} bytes per sample); "
        f"simulated in {simulated:.0f} s"
    )
    loaded = load_spec(spec_file)
    tasks: list[int] = []

    def count(index: int, total: int, *_: Any) -> None:
        if index == total:
            tasks.append(total)

    start = time.perf_counter()
    baseline = _results_text(verify(loaded, campaign, progress=count))
    alone = time.perf_counter() - start
    analysed = tasks[0] * (samples // records)
    print(f"in this process: {alone:.1f} s for {tasks[0]} record analyses")
    walls = {}
    for workers in (1, 2):
        start = time.perf_counter()
        with cluster_executor(Scheduler(workers=workers)) as executor:
            started = time.perf_counter() - start
            before = executor.client.run(_worker_usage)
            client_before = _worker_usage()[0]
            start = time.perf_counter()
            text = _results_text(verify(loaded, campaign, executor=executor))
            walls[workers] = time.perf_counter() - start
            client = _worker_usage()[0] - client_before
            after = executor.client.run(_worker_usage)
        assert text == baseline, "the cluster's results differ from the local run"
        cpu = sum(after[w][0] - before[w][0] for w in after)
        peaks = ", ".join(f"{after[w][1]:.0f}" for w in sorted(after))
        print(
            f"local:{workers}: cluster up in {started:.1f} s; verify {walls[workers]:.1f} s; "
            f"worker CPU {cpu:.1f} s = {cpu / analysed * 1e9:.0f} ns per analysed sample; "
            f"peak RSS per worker {peaks} MiB; client and scheduler CPU {client:.1f} s"
        )
    print(
        f"ratio local:1 / local:2 = {walls[1] / walls[2]:.2f}x; "
        f"in this process / local:2 = {alone / walls[2]:.2f}x; results.json identical"
    )


if __name__ == "__main__":
    main()
