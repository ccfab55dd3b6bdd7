"""Class 3 of issue 17: a write that fails leaves the previous file whole; no write replaces a
file without being asked, nor an input (whatever the link); a campaign appears all at once."""

from __future__ import annotations

import os
import shutil
import threading
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ecssgyro.cli.app import main
from ecssgyro.core import files
from ecssgyro.core.errors import OutputError
from ecssgyro.core.files import write_atomically
from ecssgyro.sim import run as sim_run
from tests.reliability.conftest import FMM, Copier, snapshot

# --- the atomic writer under injected faults ------------------------------------------------

FAULTS = ("write", "fsync", "replace")


@settings(
    max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(old=st.binary(max_size=2000), new=st.binary(max_size=20000), fault=st.sampled_from(FAULTS))
def test_a_failing_write_leaves_the_previous_file_whole_and_no_debris(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, old: bytes, new: bytes, fault: str
) -> None:
    folder = tmp_path / f"w{abs(hash((old, new, fault)))}"
    folder.mkdir()
    target = folder / "results.json"
    target.write_bytes(old)

    def broken(*args: object, **kwargs: object) -> None:
        raise OSError(28, "No space left on device")

    with monkeypatch.context() as patch:
        if fault == "write":
            real_open = Path.open

            def short_open(self: Path, mode: str = "r", *a: object, **k: object) -> object:
                handle = real_open(self, mode, *a, **k)  # type: ignore[arg-type]
                if "w" in mode:
                    handle.write = broken  # type: ignore[method-assign]
                return handle

            patch.setattr(Path, "open", short_open)
        elif fault == "fsync":
            patch.setattr(os, "fsync", broken)
        else:
            patch.setattr(os, "replace", broken)
        with pytest.raises(OutputError, match="No space left") as raised:
            write_atomically(target, new, replace=True)
    assert "unchanged" in str(raised.value)
    assert target.read_bytes() == old
    assert sorted(p.name for p in folder.iterdir()) == ["results.json"]


def test_without_replace_an_existing_file_is_never_overwritten(tmp_path: Path) -> None:
    target = tmp_path / "report.html"
    target.write_text("mine", encoding="utf-8")
    with pytest.raises(OutputError, match="exists"):
        write_atomically(target, "theirs")
    assert target.read_text(encoding="utf-8") == "mine"


def test_of_two_writers_racing_for_one_name_exactly_one_wins(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # both pass the existence check (disabled here), then only one link can take the name
    monkeypatch.setattr(files, "check_target", lambda path, replace: None)
    target = tmp_path / "results.json"
    barrier = threading.Barrier(8)
    outcomes: list[str] = []

    def writer(number: int) -> None:
        barrier.wait()
        try:
            write_atomically(target, f"run {number}\n" * 1000)
            outcomes.append("won")
        except OutputError:
            outcomes.append("refused")

    threads = [threading.Thread(target=writer, args=(n,)) for n in range(8)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert sorted(outcomes) == ["refused"] * 7 + ["won"]
    lines = set(target.read_text(encoding="utf-8").splitlines())
    assert len(lines) == 1  # one writer's bytes, not a mix
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results.json"]


# --- what the commands refuse to write over -------------------------------------------------


def _verify(spec: Path, campaign: Path, out: Path, *extra: str) -> list[str]:
    return ["verify", str(spec), str(campaign), "-o", str(out), "--quiet", *extra]


def test_verify_never_writes_over_a_hard_link_to_its_spec(
    spec_file: Path, pristine: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "spec.yaml"
    shutil.copy(spec_file, spec)
    link = tmp_path / "results.json"
    os.link(spec, link)
    before = spec.read_bytes()
    assert main(_verify(spec, pristine, link, "--force")) == 2
    assert "also an input" in capsys.readouterr().err
    assert spec.read_bytes() == before


def test_verify_never_writes_over_one_of_the_campaigns_records(
    spec_file: Path, damaged: Copier, capsys: pytest.CaptureFixture[str]
) -> None:
    campaign = damaged()
    record = sorted((campaign.parent / "records").rglob("*.npz"))[0]
    before = snapshot(campaign.parent)
    assert main(_verify(spec_file, campaign, record, "--force")) == 2
    assert "also an input" in capsys.readouterr().err
    assert snapshot(campaign.parent) == before


@pytest.mark.parametrize("where", ["a folder", "under a file", "in a missing folder"])
def test_an_output_path_that_cannot_be_a_file_is_one_clean_line(
    where: str, spec_file: Path, pristine: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "plain").write_text("x", encoding="utf-8")
    out = {
        "a folder": tmp_path,
        "under a file": tmp_path / "plain" / "results.json",
        "in a missing folder": tmp_path / "nowhere" / "results.json",
    }[where]
    assert main(_verify(spec_file, pristine, out)) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err


def test_schema_asks_before_replacing_a_changed_schema_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["schema", "-o", str(tmp_path)]) == 0
    edited = tmp_path / "spec.schema.json"
    edited.write_text("{}\n", encoding="utf-8")
    assert main(["schema", "-o", str(tmp_path)]) == 2
    assert "not overwriting" in capsys.readouterr().err
    assert edited.read_text(encoding="utf-8") == "{}\n"
    assert main(["schema", "-o", str(tmp_path), "--force"]) == 0
    assert edited.read_text(encoding="utf-8") != "{}\n"


# --- simulate: a campaign appears whole, or not at all --------------------------------------


class _Killed(BaseException):
    """Stands for SIGKILL or Ctrl-C half-way through the records."""


def _kill_after_first_record(monkeypatch: pytest.MonkeyPatch) -> None:
    real = sim_run._write_records
    calls = {"count": 0}

    def dying(*args: object, **kwargs: object) -> object:
        calls["count"] += 1
        if calls["count"] > 1:
            raise _Killed
        return real(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(sim_run, "_write_records", dying)


def _simulate(profile_folder: Path, out: Path, *, seed: int, force: bool) -> None:
    profiles = [profile_folder / "a.yaml", profile_folder / "b.yaml"]
    for path in profiles:
        path.write_text(
            f"name: {path.stem}\nrole: static\nsite: {{name: T, latitude: 43.56 deg}}\n"
            "segments:\n  - {kind: static, duration: 60 s}\n",
            encoding="utf-8",
        )
    sim_run.simulate_campaign(
        FMM / "astrix120-fog.yaml", profiles, out, seed=seed, formats=("npz",), force=force
    )


def test_simulate_killed_half_way_leaves_no_campaign_behind(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    _kill_after_first_record(monkeypatch)
    out = tmp_path / "campaign"
    with pytest.raises(_Killed):
        _simulate(tmp_path, out, seed=1, force=False)
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.yaml", "b.yaml"]


def test_simulate_force_killed_half_way_leaves_the_old_campaign_whole(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    out = tmp_path / "campaign"
    _simulate(tmp_path, out, seed=1, force=False)
    before = snapshot(out)
    _kill_after_first_record(monkeypatch)
    with pytest.raises(_Killed):
        _simulate(tmp_path, out, seed=2, force=True)
    assert snapshot(out) == before
    monkeypatch.undo()
    _simulate(tmp_path, out, seed=2, force=True)
    after = snapshot(out)
    assert after.keys() == before.keys() and after != before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.yaml", "b.yaml", "campaign"]
