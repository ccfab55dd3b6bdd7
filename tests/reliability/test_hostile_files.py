"""Classes 5 and 8 of issue 17: damaged or hostile record files give one clean line quoting
at most a short escaped excerpt; files a document names stay inside its folder."""

from __future__ import annotations

import io
import json
import os
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ecssgyro.cli.app import main
from ecssgyro.core.errors import MAX_MESSAGE, RecordError, SpecError
from ecssgyro.data.readers import read_record
from ecssgyro.report.datasheet import datasheet_view
from ecssgyro.spec.loader import load_spec
from tests.reliability.conftest import Copier
from tests.unit.report_helpers import tiny_png

SETTINGS = settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)


def _npz_bytes(samples: int = 200) -> bytes:
    buffer = io.BytesIO()
    np.savez(buffer, **{"time[s]": np.arange(samples) * 0.1, "rate[deg/h]": np.zeros(samples)})
    return buffer.getvalue()


GOOD_NPZ = _npz_bytes()


def _read(path: Path) -> None:
    """Read a record; anything but a RecordError (or success) fails the test."""
    try:
        read_record(path, sample_rate=10.0, unit="deg/h") if path.suffix == ".npy" else (
            read_record(path)
        )
    except RecordError as error:
        text = str(error)
        assert "\n" not in text and len(text) <= MAX_MESSAGE + 3


@SETTINGS
@given(cut=st.integers(min_value=0, max_value=len(GOOD_NPZ) - 1))
def test_an_npz_cut_anywhere_is_a_record_error(tmp_path: Path, cut: int) -> None:
    path = tmp_path / "cut.npz"
    path.write_bytes(GOOD_NPZ[:cut])
    _read(path)


@SETTINGS
@given(
    flips=st.lists(
        st.tuples(st.integers(0, len(GOOD_NPZ) - 1), st.integers(1, 255)), min_size=1, max_size=8
    )
)
def test_an_npz_with_damaged_bytes_is_read_or_refused_cleanly(
    tmp_path: Path, flips: list[tuple[int, int]]
) -> None:
    data = bytearray(GOOD_NPZ)
    for offset, mask in flips:
        data[offset] ^= mask
    path = tmp_path / "flipped.npz"
    path.write_bytes(bytes(data))
    _read(path)


@SETTINGS
@given(data=st.binary(max_size=3000), suffix=st.sampled_from([".npz", ".npy", ".csv", ".h5"]))
def test_garbage_in_any_record_format_is_a_record_error(
    tmp_path: Path, data: bytes, suffix: str
) -> None:
    path = tmp_path / f"garbage{suffix}"
    path.write_bytes(data)
    _read(path)


def _npy_claiming(samples: int) -> bytes:
    buffer = io.BytesIO()
    np.lib.format.write_array(buffer, np.zeros(10))
    raw = buffer.getvalue()
    claimed = f"({samples},)".encode()
    return raw.replace(b"(10,)", claimed + b" " * max(0, 5 - len(claimed)), 1)


def test_an_npy_header_claiming_a_terabyte_is_refused_without_allocating(tmp_path: Path) -> None:
    for name, write in {
        "huge.npy": lambda p: p.write_bytes(_npy_claiming(10**12)),
        "huge.npz": lambda p: _zip(p, {"rate[deg/h].npy": _npy_claiming(10**12)}),
    }.items():
        path = tmp_path / name
        write(path)
        with pytest.raises(RecordError):
            read_record(path, sample_rate=10.0, unit="deg/h")


def _zip(path: Path, members: dict[str, bytes]) -> None:
    with zipfile.ZipFile(path, "w") as archive:
        for name, data in members.items():
            archive.writestr(name, data)


def test_object_arrays_are_refused_and_never_unpickled(tmp_path: Path) -> None:
    path = tmp_path / "objects.npz"
    np.savez(path, **{"time[s]": np.arange(3.0), "rate[deg/h]": np.array([1, "x", None])})
    with pytest.raises(RecordError, match="Python objects"):
        read_record(path)


def test_a_20_mb_column_name_is_quoted_as_a_short_excerpt(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "wide.csv"
    path.write_text("time[s]," + "x" * 20_000_000 + "\n0,1\n0.1,2\n", encoding="utf-8")
    assert main(["noise", str(path)]) == 2
    err = capsys.readouterr().err
    assert len(err) < 1000 and "characters)" in err


def test_terminal_escapes_in_a_spec_never_reach_the_terminal(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "spec.yaml"
    spec.write_text(
        'ecssgyro: 1\ndocument: {id: X, issue: "1"}\n"bad\\e]0;owned\\akey": 1\n'
        "requirements:\n"
        '  - {id: A, metric: "noise.\\e[2Jarw", limit: "5 \\e[31mfurlong"}\n',
        encoding="utf-8",
    )
    main(["check", str(spec)])
    main(["datasheet", str(spec), "-o", str(tmp_path / "sheet.html")])
    captured = capsys.readouterr()
    for stream in (captured.out, captured.err):
        assert "\x1b" not in stream and "\x07" not in stream
    assert "\\x1b" in captured.out + captured.err


# --- class 8: files a document names stay in its folder ----------------------------------


def _spec_with_logo(folder: Path, logo: str) -> Path:
    spec = folder / "spec.yaml"
    spec.write_text(
        'ecssgyro: 1\ndocument: {id: X, issue: "1"}\n'
        f"product: {{name: G, logo: {json.dumps(logo)}}}\nrequirements: []\n",
        encoding="utf-8",
    )
    return spec


@pytest.mark.parametrize("how", ["absolute", "dot-dot", "symlink out", "text named .png"])
def test_a_spec_image_outside_its_folder_or_not_an_image_is_refused(
    how: str, tmp_path: Path
) -> None:
    outside = tmp_path / "secret.png"
    outside.write_bytes(tiny_png())
    folder = tmp_path / "spec"
    folder.mkdir()
    if how == "symlink out":
        os.symlink(outside, folder / "logo.png")
    (folder / "notes.png").write_text("password=hunter2\n", encoding="utf-8")
    logo = {
        "absolute": str(outside),
        "dot-dot": "../secret.png",
        "symlink out": "logo.png",
        "text named .png": "notes.png",
    }[how]
    with pytest.raises(SpecError) as raised:
        datasheet_view(load_spec(_spec_with_logo(folder, logo)))
    assert ("outside the spec's folder" if how != "text named .png" else "image/png data") in str(
        raised.value
    )


def test_an_image_inside_the_folder_is_embedded(tmp_path: Path) -> None:
    (tmp_path / "art").mkdir()
    (tmp_path / "art" / "logo.png").write_bytes(tiny_png())
    view = datasheet_view(load_spec(_spec_with_logo(tmp_path, "art/logo.png")))
    assert view.logo is not None and view.logo.data == tiny_png()


@pytest.mark.parametrize("how", ["absolute", "dot-dot", "symlink out"])
def test_a_campaign_record_outside_its_folder_is_refused_without_reading_it(
    how: str,
    spec_file: Path,
    damaged: Copier,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    campaign = damaged(hashes=False)
    secret = tmp_path / "secret.csv"
    secret.write_text("root:x:0:0:the first line\n", encoding="utf-8")
    data = yaml.safe_load(campaign.read_text(encoding="utf-8"))
    name = {"absolute": str(secret), "dot-dot": "../secret.csv", "symlink out": "link.csv"}[how]
    if how == "symlink out":
        os.symlink(secret, campaign.parent / "link.csv")
    data["records"][0].update(file=name, format="csv", alternates=[])
    campaign.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    out = tmp_path / "results.json"
    assert main(["verify", str(spec_file), str(campaign), "-o", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "campaign's folder" in err and "root:x" not in err and not out.exists()
