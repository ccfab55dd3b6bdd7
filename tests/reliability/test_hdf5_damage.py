"""Class 5 of issue 17 for HDF5: a record whose internal structure is damaged can make the
HDF5 library loop for ever or crash the process; read through ecssgyro it is one clean line,
in bounded time, whatever the library does.

The two files of `data/` were found by flipping 8 random bytes of a chunked, compressed
record with attributes (`docs/reliability.md`): with h5py 3.16 / HDF5 2.0.0,
`hdf5-hang.h5` never returns from h5py (it loops inside the library) and `hdf5-crash.h5`
ends the process with a segmentation fault. Each is first shown to do so in a bare child
that reads it with h5py alone, then read through `read_record`, the CLI and `verify`.
"""

from __future__ import annotations

import io
import random
import re
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ecssgyro.cli.app import main
from ecssgyro.core.errors import MAX_MESSAGE, RecordError
from ecssgyro.data import hdf5_check
from ecssgyro.data.readers import read_record
from tests.reliability.conftest import Copier

h5py = pytest.importorskip("h5py")

DATA = Path(__file__).parent / "data"
HANG, CRASH = DATA / "hdf5-hang.h5", DATA / "hdf5-crash.h5"
#: The library the two files were found with; elsewhere they may fail another way.
FOUND_WITH = "2.0.0"
LIMIT = 4.0
#: h5py alone reading every dataset with its attributes, as any reader of a record does.
BARE_READ = """
import sys, h5py
def visit(name, item):
    if isinstance(item, h5py.Dataset):
        dict(item.attrs)
        item[()]
h5py.File(sys.argv[1], "r").visititems(visit)
"""


@pytest.fixture(autouse=True)
def _short_limit(monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    """A few seconds instead of the default 30 (a clean read of these files takes < 1 s)."""
    monkeypatch.setattr(hdf5_check, "BASE_SECONDS", LIMIT)
    hdf5_check._checked.cache_clear()
    yield
    hdf5_check._checked.cache_clear()


def _same_library() -> bool:
    return str(h5py.version.hdf5_version) == FOUND_WITH


def _bare(path: Path, timeout: float) -> int | None:
    """Exit code of h5py alone reading the file's structure; None when it did not return."""
    try:
        return subprocess.run(
            [sys.executable, "-c", BARE_READ, str(path)], capture_output=True, timeout=timeout
        ).returncode
    except subprocess.TimeoutExpired:
        return None


def test_the_files_do_hang_and_crash_the_library() -> None:
    if not _same_library():
        pytest.skip(
            f"the files were found with HDF5 {FOUND_WITH}, this is {h5py.version.hdf5_version}"
        )
    assert _bare(HANG, timeout=2 * LIMIT) is None
    assert _bare(CRASH, timeout=60) == -11


def test_a_file_that_hangs_the_library_is_refused_in_bounded_time() -> None:
    start = time.monotonic()
    with pytest.raises(RecordError) as refused:
        read_record(HANG)
    assert time.monotonic() - start < LIMIT + 15
    text = str(refused.value)
    assert text.startswith(f"{HANG}: cannot read the HDF5 file: ") and "\n" not in text
    if _same_library():
        assert f"did not finish reading it in {LIMIT:.0f} s" in text


def test_a_file_that_crashes_the_library_is_refused_and_this_process_lives() -> None:
    with pytest.raises(RecordError) as refused:
        read_record(CRASH)
    if _same_library():
        assert "the HDF5 library crashed reading it (signal 11)" in str(refused.value)


def test_the_cli_answers_one_line_for_each(capsys: pytest.CaptureFixture[str]) -> None:
    for path in (HANG, CRASH):
        code = main(["noise", str(path), "--sample-rate", "100Hz"])
        err = capsys.readouterr().err
        assert code == 2 and err.count("\n") == 1, err
        assert err.startswith(f"error: {path}: cannot read the HDF5 file")


def test_a_sound_file_is_checked_once_and_read(tmp_path: Path) -> None:
    path = tmp_path / "r.h5"
    with h5py.File(path, "w") as handle:
        handle.create_dataset("time", data=np.arange(100) * 0.1, chunks=(10,), compression="gzip")
        handle["time"].attrs["unit"] = "s"
        handle["rate[deg/h]"] = np.zeros(100)
    assert read_record(path).output.size == 100
    assert read_record(path).output.size == 100
    assert hdf5_check._checked.cache_info().hits == 1


def test_a_file_without_the_signature_is_refused_without_a_child(tmp_path: Path) -> None:
    path = tmp_path / "r.h5"
    path.write_bytes(b"\x00" * 4096)
    with pytest.raises(RecordError, match="no HDF5 signature"):
        read_record(path)
    assert hdf5_check._checked.cache_info().misses == 0
    # a user block before the superblock: the signature at 512 is found
    source = tmp_path / "plain.h5"
    with h5py.File(source, "w", userblock_size=512) as handle:
        handle["time[s]"] = np.arange(10) * 0.1
        handle["rate[deg/h]"] = np.zeros(10)
    assert hdf5_check.has_signature(source)


def _chunked_record() -> bytes:
    """A small record laid out as the two found files: chunked, compressed, attributes."""
    buffer = io.BytesIO()
    with h5py.File(buffer, "w") as handle:
        handle.attrs["serial"] = np.bytes_(b"A120-001")
        time_ = handle.create_dataset(
            "time", data=np.arange(400) * 0.01, chunks=(50,), compression="gzip", shuffle=True
        )
        time_.attrs["unit"] = "s"
        rate = handle.create_dataset(
            "rate", data=np.sin(np.arange(400) * 0.01), chunks=(25,), compression="gzip"
        )
        rate.attrs["unit"] = "deg/h"
    return buffer.getvalue()


CHUNKED = _chunked_record()


@settings(
    max_examples=6, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(seed=st.integers(0, 2**32 - 1))
def test_flipped_bytes_anywhere_are_read_or_refused_cleanly(tmp_path: Path, seed: int) -> None:
    draw = random.Random(seed)
    data = bytearray(CHUNKED)
    for _ in range(8):
        data[draw.randrange(len(data))] = draw.randrange(256)
    path = tmp_path / f"flipped-{seed}.h5"
    path.write_bytes(bytes(data))
    try:
        read_record(path)
    except RecordError as error:
        assert "\n" not in str(error) and len(str(error)) <= MAX_MESSAGE + 3


def test_verify_refuses_a_campaign_record_that_hangs_the_library(
    damaged: Copier, spec_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    campaign = damaged(hashes=False)
    text = campaign.read_text(encoding="utf-8")
    (first,) = re.findall(r"records/[^\s]+_X_raw\.npz", text)[:1]
    hung = Path(first).with_suffix(".h5")
    shutil.copyfile(HANG, campaign.parent / hung)
    campaign.write_text(text.replace(first, hung.as_posix()), encoding="utf-8")
    start = time.monotonic()
    code = main(["verify", str(spec_file), str(campaign), "-o", str(tmp_path / "r.json"), "-q"])
    assert time.monotonic() - start < LIMIT + 60
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1, err
    assert f"{hung.name}: cannot read the HDF5 file: " in err and "no results written" in err
    assert not (tmp_path / "r.json").exists()
