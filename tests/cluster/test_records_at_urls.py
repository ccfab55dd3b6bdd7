"""Records named by fsspec URLs: read in blocks from a local S3 server (moto) or file://,
their SHA-256 taken in the same pass and checked against the campaign."""

from __future__ import annotations

import hashlib
import io
import json
import zipfile
from pathlib import Path

import numpy as np
import pytest

from ecssgyro.core.errors import RecordError
from ecssgyro.data.digest import record_sha256
from ecssgyro.data.readers import read_record
from ecssgyro.data.remote import DigestingFile, open_url
from tests.cluster.conftest import S3, Tiny, run_verify, to_urls


def _same_verdicts(on_s3: bytes, local: bytes) -> None:
    """Everything the same but the records' names (s3://tiny/records/... for records/...)
    and the campaign file that names them."""
    left = json.loads(on_s3.decode("utf-8").replace("s3://tiny/", ""))
    right = json.loads(local)
    assert left.pop("campaign") != right.pop("campaign")
    assert left == right


def test_the_digest_of_a_file_read_out_of_order_is_its_sha256(tmp_path: Path) -> None:
    """The zip directory read first, members in order, a gap stepped over, the rest last."""
    path = tmp_path / "r.npz"
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_STORED) as archive:
        for name in ("time[s]", "rate[deg/h]", "temperature[degC]"):
            archive.writestr(f"{name}.npy", np.arange(5000.0).tobytes())
    data = path.read_bytes()
    with DigestingFile(path.open("rb"), str(path)) as remote:
        remote.seek(-22, io.SEEK_END)
        remote.read(22)
        remote.seek(0)
        remote.read(1000)
        remote.seek(1100)  # a small gap: read through for the digest
        remote.read(30000)
        assert remote.sha256() == hashlib.sha256(data).hexdigest()
        assert remote.delivered < 2 * len(data)


def test_a_file_url_record_reads_as_its_local_path(tiny: Tiny) -> None:
    local = next(tiny.campaign.parent.rglob("*.npz"))
    heard: list[str] = []
    record = read_record(local.as_uri(), digest=heard.append)
    expected = read_record(local)
    np.testing.assert_array_equal(record.output, expected.output)
    np.testing.assert_array_equal(record.timestamps, expected.timestamps)
    assert heard == [hashlib.sha256(local.read_bytes()).hexdigest()]
    assert record_sha256(local.as_uri()) == heard[0]


def test_a_missing_url_is_one_record_error_naming_it(tmp_path: Path) -> None:
    url = (tmp_path / "gone.npz").as_uri()
    with pytest.raises(RecordError, match="cannot be read \\(not found\\)") as raised:
        open_url(url)
    assert str(raised.value).startswith(url)


@pytest.fixture(scope="module")
def s3_campaign(tiny: Tiny, s3_server: S3, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The tiny campaign's records in a bucket of the local S3 server; the campaign names
    them s3://tiny/records/..."""
    storage = s3_server.storage()
    storage.mkdir("tiny")
    for record in sorted(tiny.campaign.parent.rglob("*.npz")):
        storage.put_file(str(record), f"tiny/{record.relative_to(tiny.campaign.parent)}")
    return to_urls(tiny.campaign, "s3://tiny/", tmp_path_factory.mktemp("s3-campaign"))


def _verify_on_s3(tiny: Tiny, s3_server: S3, s3_campaign: Path, output: Path, *extra: str) -> bytes:
    done = run_verify(tiny.spec, s3_campaign, output, *extra, env=s3_server.env)
    assert done.returncode in (0, 1), done.stderr
    return output.read_bytes()


def test_records_on_s3_verify_as_the_local_ones(
    tiny: Tiny, s3_server: S3, s3_campaign: Path, tmp_path: Path
) -> None:
    on_s3 = _verify_on_s3(tiny, s3_server, s3_campaign, tmp_path / "s3.json")
    _same_verdicts(on_s3, tiny.results)
    results = json.loads(on_s3)
    assert results["requirements"][0]["records"][0]["file"].startswith("s3://tiny/records/")


@pytest.mark.slow
def test_records_on_s3_verify_on_a_local_cluster_as_in_one_process(
    tiny: Tiny, s3_server: S3, s3_campaign: Path, tmp_path: Path
) -> None:
    here = _verify_on_s3(tiny, s3_server, s3_campaign, tmp_path / "s3.json")
    spread = _verify_on_s3(
        tiny, s3_server, s3_campaign, tmp_path / "s3-cluster.json", "--scheduler", "local:2"
    )
    assert spread == here


def test_a_record_missing_from_the_bucket_is_one_error_naming_it_and_nothing_written(
    tiny: Tiny, s3_server: S3, s3_campaign: Path, tmp_path: Path
) -> None:
    text = s3_campaign.read_text(encoding="utf-8")
    first = text.index("s3://tiny/records/")
    name = text[first : text.index("\n", first)]
    broken = tmp_path / "campaign.yaml"
    broken.write_text(text.replace(name, name.replace(".npz", "-lost.npz"), 1), encoding="utf-8")
    output = tmp_path / "results.json"
    done = run_verify(tiny.spec, broken, output, env=s3_server.env)
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert name.replace(".npz", "-lost.npz") in lines[0] and "not found" in lines[0]
    assert "no results written" in lines[0]
    assert not output.exists()


@pytest.mark.parametrize("where", ["data", pytest.param("directory", marks=pytest.mark.slow)])
def test_a_record_changed_in_the_bucket_is_refused_by_its_sha256(
    tiny: Tiny, s3_server: S3, s3_campaign: Path, tmp_path: Path, where: str
) -> None:
    """A byte of an array (still readable) or of the zip directory (no longer readable):
    the SHA-256 speaks first either way."""
    storage = s3_server.storage()
    record = sorted(tiny.campaign.parent.rglob("*_raw.npz"))[0]  # the analyses read raw
    key = f"tiny/changed-{where}/{record.name}"
    data = bytearray(record.read_bytes())
    data[len(data) // 2 if where == "data" else -30] ^= 1
    storage.pipe_file(key, bytes(data))
    relative = record.relative_to(tiny.campaign.parent).as_posix()
    broken = tmp_path / "campaign.yaml"
    text = s3_campaign.read_text(encoding="utf-8")
    broken.write_text(text.replace(f"s3://tiny/{relative}", f"s3://{key}"), encoding="utf-8")
    done = run_verify(tiny.spec, broken, tmp_path / "results.json", env=s3_server.env)
    assert done.returncode == 2
    assert "SHA-256" in done.stderr and f"s3://{key}" in done.stderr, done.stderr
    assert not (tmp_path / "results.json").exists()


def test_a_campaign_names_a_record_by_url_in_full_and_protects_only_local_files(
    tiny: Tiny, tmp_path: Path
) -> None:
    from ecssgyro.data.campaign import load_campaign

    campaign_file = to_urls(tiny.campaign, "s3://bucket/", tmp_path)
    campaign = load_campaign(campaign_file)
    first = campaign.records[0]
    assert first.file.startswith("s3://bucket/records/")
    assert campaign.record_path(first, campaign_file) == first.file
    assert campaign.files(campaign_file) == []  # nothing local to protect from -o
    local = load_campaign(tiny.campaign)
    assert len(local.files(tiny.campaign)) == len(local.records)
