"""Record files: the contract's columns, chunked writing equal to whole writing."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from ecssgyro.sim.records import RecordWriter, write_csv, write_npz
from ecssgyro.sim.run import simulate_campaign


def _data(n: int, offset: int = 0) -> dict[str, np.ndarray]:
    k = np.arange(offset, offset + n)
    return {
        "time[s]": (k + 1) * 0.1,
        "increment[arcsec]": np.sin(k) * 0.01,
        "valid": (k % 7 != 0).astype(np.int64),
    }


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_chunked_writer_gives_the_bytes_of_the_whole(tmp_path: Path) -> None:
    whole = _data(1000)
    write_csv(tmp_path / "whole.csv", whole, ["a comment"])
    write_npz(tmp_path / "whole.npz", whole)
    writer = RecordWriter(tmp_path / "cut", ("csv", "npz"), 1000, ["a comment"])
    for first, size in ((0, 1), (1, 333), (334, 666)):
        writer.append(_data(size, first))
    files = writer.close()
    assert sorted(f.name for f in files) == ["cut.csv", "cut.npz"]
    assert _sha(tmp_path / "cut.csv") == _sha(tmp_path / "whole.csv")
    assert _sha(tmp_path / "cut.npz") == _sha(tmp_path / "whole.npz")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["cut.csv", "cut.npz", "whole.csv", "whole.npz"]
    )  # no temporary file left
    with np.load(tmp_path / "cut.npz") as arrays:
        assert np.array_equal(arrays["increment[arcsec]"], whole["increment[arcsec]"])
        assert arrays["valid"].dtype == np.int64


def test_campaign_files_do_not_depend_on_the_chunk_size(tmp_path: Path) -> None:
    model = tmp_path / "m.yaml"
    model.write_text(
        "name: m\naxes: [{name: Z, direction: [0, 0, 1]}]\ninput_range: 10 deg/s\n"
        "output: {sample_rate: 10 Hz, angle_lsb: 0.01 arcsec}\n"
        "noise: {arw: 0.01 deg/sqrt(h), bias_instability: 0.01 deg/h, rrw: 0.01 deg/h/sqrt(h)}\n"
        "timing: {delay: 0.37 s, time_tag_jitter: 1 ms}\n",
        encoding="utf-8",
    )
    profile = tmp_path / "p.yaml"
    profile.write_text(
        "name: p\nrole: switch-on\nsite: {latitude: 45 deg}\nstart: switch-on\n"
        "segments: [{kind: static, duration: 100 s}]\n"
        "commands: [{at: 40 s, command: power_off}, {at: 50 s, command: power_on}]\n",
        encoding="utf-8",
    )
    digests = []
    for chunk in (1 << 18, 37):
        out = tmp_path / f"out{chunk}"
        simulate_campaign(model, [profile], out, seed=3, chunk=chunk)
        digests.append({p.name: _sha(p) for p in sorted(out.rglob("*")) if p.is_file()})
    assert digests[0] == digests[1]
    # units simulated in parallel processes give the same files and campaign
    digests = []
    for jobs in (1, 2):
        out = tmp_path / f"jobs{jobs}"
        simulate_campaign(model, [profile], out, units=3, seed=3, jobs=jobs)
        digests.append(
            {p.relative_to(out).as_posix(): _sha(p) for p in sorted(out.rglob("*")) if p.is_file()}
        )
    assert len(digests[0]) == 13  # 3 units x (raw, filtered) x (CSV, NPZ), the campaign
    assert digests[0] == digests[1]
