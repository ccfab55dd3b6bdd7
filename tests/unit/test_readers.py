"""Reading test records: each format, each unit, each error the reader promises to name."""

from __future__ import annotations

import builtins
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ecssgyro.core.errors import RecordError
from ecssgyro.data.readers import read_record
from ecssgyro.data.record import OutputKind, Record, check_time_axis, unwrap_counter

DEG_H = math.pi / 180.0 / 3600.0
ARCSEC = math.pi / 180.0 / 3600.0


def write_csv(path: Path, header: str, rows: list[str], comments: tuple[str, ...] = ()) -> Path:
    path.write_text("\n".join([*comments, header, *rows]) + "\n", encoding="utf-8")
    return path


def test_csv_with_units_in_header(tmp_path: Path) -> None:
    rows = [f"{0.1 * i:.1f},{1.0 + i},{20.0 + i},1,{i % 2},{i}" for i in range(5)]
    path = write_csv(
        tmp_path / "r.csv",
        "time[s],rate[deg/h],temperature[degC],valid,health,applied_rate[deg/s]",
        rows,
        comments=("# unit 7, run 3",),
    )
    record = read_record(path)
    assert record.kind is OutputKind.RATE
    assert record.size == 5
    assert record.sample_interval == pytest.approx(0.1)
    np.testing.assert_allclose(record.output, (1.0 + np.arange(5)) * DEG_H, rtol=1e-14)
    np.testing.assert_allclose(record.rate(), record.output)
    assert record.temperature is not None
    np.testing.assert_allclose(record.temperature, 293.15 + np.arange(5), rtol=1e-14)
    assert record.valid is not None and record.valid.all()
    assert record.health is not None and list(record.health) == [0, 1, 0, 1, 0]
    assert record.applied_rate is not None
    np.testing.assert_allclose(record.applied_rate, np.radians(np.arange(5)), rtol=1e-14)
    assert record.first_invalid() is None


def test_csv_increment_gives_rate_and_angle(tmp_path: Path) -> None:
    rows = [f"{0.5 * i},{2.0}" for i in range(4)]
    record = read_record(write_csv(tmp_path / "r.csv", "time[s],increment[arcsec]", rows))
    assert record.kind is OutputKind.INCREMENT
    np.testing.assert_allclose(record.rate(), 4.0 * ARCSEC * np.ones(4), rtol=1e-14)
    np.testing.assert_allclose(record.angle(), 2.0 * ARCSEC * np.arange(5), rtol=1e-14)


def test_cumulated_increment_counter_is_unwrapped(tmp_path: Path) -> None:
    modulus = 1000.0
    true_angle = 3.0 * np.arange(800)  # arcsec, crosses the wrap twice
    counter = np.mod(true_angle, modulus)
    rows = [f"{0.01 * i:.2f},{c}" for i, c in enumerate(counter)]
    record = read_record(write_csv(tmp_path / "c.csv", "time[s],cumulated_increment[arcsec]", rows))
    assert record.kind is OutputKind.CUMULATED_INCREMENT
    np.testing.assert_allclose(record.output, true_angle * ARCSEC, rtol=1e-12)
    np.testing.assert_allclose(record.rate(), 300.0 * ARCSEC, rtol=1e-9)
    exact = unwrap_counter(counter, modulus)
    np.testing.assert_array_equal(exact, true_angle)


def test_unwrap_counter_underflow_with_known_modulus() -> None:
    true_angle = -2.5 * np.arange(100)
    counter = np.mod(true_angle, 64.0)
    np.testing.assert_allclose(
        unwrap_counter(counter, 64.0) - counter[0], true_angle - true_angle[0]
    )


def test_npy_bare_array_needs_unit_and_rate(tmp_path: Path) -> None:
    path = tmp_path / "r.npy"
    np.save(path, np.full(100, 3.0))
    with pytest.raises(RecordError, match="no unit"):
        read_record(path, sample_rate=10.0)
    with pytest.raises(RecordError, match="no time column"):
        read_record(path, unit="deg/h")
    record = read_record(path, sample_rate="10 Hz", unit="deg/h")
    assert record.sample_rate == pytest.approx(10.0)
    assert record.duration == pytest.approx(10.0)
    np.testing.assert_allclose(record.output, 3.0 * DEG_H)
    np.testing.assert_allclose(record.time[:3], [0.0, 0.1, 0.2])


def test_npy_in_si_stays_memory_mapped(tmp_path: Path) -> None:
    path = tmp_path / "r.npy"
    np.save(path, np.arange(1000, dtype=np.float64))
    record = read_record(path, sample_rate=1.0, unit="rad/s")
    assert isinstance(record.output, np.memmap)


def test_npy_as_increment(tmp_path: Path) -> None:
    path = tmp_path / "r.npy"
    np.save(path, np.ones(10, dtype=np.float32))
    record = read_record(path, sample_rate=2.0, unit="arcsec")
    assert record.kind is OutputKind.INCREMENT
    np.testing.assert_allclose(record.rate(), 2.0 * ARCSEC, rtol=1e-7)


def test_npz_named_columns(tmp_path: Path) -> None:
    path = tmp_path / "r.npz"
    np.savez(
        path, **{"time[s]": np.arange(10) * 0.01, "rate[deg/s]": np.ones(10), "valid": np.ones(10)}
    )
    record = read_record(path)
    assert record.sample_interval == pytest.approx(0.01)
    np.testing.assert_allclose(record.output, math.radians(1.0))


def test_hdf5_datasets(tmp_path: Path) -> None:
    h5py = pytest.importorskip("h5py")
    path = tmp_path / "r.h5"
    with h5py.File(path, "w") as handle:
        handle["time[s]"] = np.arange(20) * 0.5
        handle["rate[deg/h]"] = np.linspace(0, 1, 20)
        handle["temperature"] = np.zeros(20)
        handle["temperature"].attrs["unit"] = "degC"
    record = read_record(path)
    assert record.sample_interval == pytest.approx(0.5)
    np.testing.assert_allclose(record.output, np.linspace(0, 1, 20) * DEG_H)
    assert record.temperature is not None
    np.testing.assert_allclose(record.temperature, 273.15)


def test_hdf5_without_h5py_names_the_extra(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    real_import = builtins.__import__

    def no_h5py(name: str, *args: Any, **kwargs: Any) -> Any:
        if name == "h5py":
            raise ImportError("no h5py")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_h5py)
    path = tmp_path / "r.h5"
    path.write_bytes(b"")
    with pytest.raises(RecordError, match=r"ecssgyro\[hdf5\]"):
        read_record(path)


def test_column_choice(tmp_path: Path) -> None:
    rows = [f"{i},{i},{2 * i}" for i in range(5)]
    path = write_csv(tmp_path / "r.csv", "time[s],gyro_x[deg/h],gyro_y[deg/h]", rows)
    with pytest.raises(RecordError, match="no output column"):
        read_record(path)
    assert read_record(path, column="gyro_y").output[1] == pytest.approx(2 * DEG_H)
    with pytest.raises(RecordError, match="no column 'gyro_z'"):
        read_record(path, column="gyro_z")


def test_unit_option_for_header_without_unit(tmp_path: Path) -> None:
    path = write_csv(tmp_path / "r.csv", "time[s],rate", [f"{i},1" for i in range(5)])
    with pytest.raises(RecordError, match="has no unit"):
        read_record(path)
    assert read_record(path, unit="deg/s").output[0] == pytest.approx(math.radians(1))


# --- errors: one line, with row and column --------------------------------------------------


def error_of(path: Path, **options: Any) -> RecordError:
    with pytest.raises(RecordError) as info:
        read_record(path, **options)
    assert "\n" not in str(info.value)
    return info.value


def test_non_numeric_cell_names_row_and_column(tmp_path: Path) -> None:
    rows = ["0,1", "1,2", "2,abc", "3,4"]
    error = error_of(write_csv(tmp_path / "r.csv", "time[s],rate[deg/h]", rows, ("# c",)))
    assert (
        "row 3" in error.message and "'rate[deg/h]'" in error.message and "'abc'" in error.message
    )
    assert error.where is not None and error.where.line == 5 and error.where.column == 2


def test_empty_cell(tmp_path: Path) -> None:
    error = error_of(write_csv(tmp_path / "r.csv", "time[s],rate[deg/h]", ["0,1", "1,"]))
    assert "row 2" in error.message and "empty cell" in error.message


def test_missing_cell(tmp_path: Path) -> None:
    error = error_of(write_csv(tmp_path / "r.csv", "time[s],rate[deg/h],valid", ["0,1,1", "1,2"]))
    assert "row 2" in error.message and "'valid' is missing" in error.message


def test_nan_cell(tmp_path: Path) -> None:
    error = error_of(write_csv(tmp_path / "r.csv", "time[s],rate[deg/h]", ["0,1", "1,2", "2,nan"]))
    assert "row 3" in error.message and "'rate[deg/h]'" in error.message
    assert error.where is not None and error.where.line == 4


def test_nan_in_npy_names_sample(tmp_path: Path) -> None:
    path = tmp_path / "r.npy"
    data = np.ones(50)
    data[17] = np.nan
    np.save(path, data)
    assert "sample 17" in error_of(path, unit="deg/h", sample_rate=1.0).message


def test_unknown_unit(tmp_path: Path) -> None:
    error = error_of(write_csv(tmp_path / "r.csv", "time[s],rate[gizmo/h]", ["0,1", "1,1"]))
    assert "rate[gizmo/h]" in error.message and "unknown unit" in error.message


def test_wrong_dimension(tmp_path: Path) -> None:
    error = error_of(write_csv(tmp_path / "r.csv", "time[m],rate[deg/h]", ["0,1", "1,1"]))
    assert "time[m]" in error.message


def test_time_gap_reported_with_position(tmp_path: Path) -> None:
    times = [0.0, 0.1, 0.2, 0.5, 0.6]
    error = error_of(
        write_csv(tmp_path / "r.csv", "time[s],rate[deg/h]", [f"{t},1" for t in times])
    )
    assert "gap" in error.message and "row 4" in error.message and "t = 0.5 s" in error.message


def test_non_monotonic_time(tmp_path: Path) -> None:
    times = [0.0, 0.1, 0.2, 0.15, 0.3]
    error = error_of(
        write_csv(tmp_path / "r.csv", "time[s],rate[deg/h]", [f"{t},1" for t in times])
    )
    assert "backwards" in error.message and "row 4" in error.message


def test_non_uniform_time(tmp_path: Path) -> None:
    times = [0.0, 0.1, 0.2, 0.32, 0.4, 0.5]
    error = error_of(
        write_csv(tmp_path / "r.csv", "time[s],rate[deg/h]", [f"{t},1" for t in times])
    )
    assert "non-uniform" in error.message and "row 4" in error.message


def test_invalid_valid_flag(tmp_path: Path) -> None:
    error = error_of(write_csv(tmp_path / "r.csv", "time[s],rate[deg/h],valid", ["0,1,1", "1,1,2"]))
    assert "row 2" in error.message and "'valid'" in error.message


def test_unknown_format_and_missing_file(tmp_path: Path) -> None:
    (tmp_path / "r.xlsx").write_text("x")
    assert "unknown record format" in error_of(tmp_path / "r.xlsx").message
    assert "not found" in error_of(tmp_path / "none.csv").message


def test_record_checks_lengths() -> None:
    with pytest.raises(RecordError, match="temperature has 3 samples"):
        Record(
            output=np.zeros(4), kind=OutputKind.RATE, sample_interval=1.0, temperature=np.zeros(3)
        )
    with pytest.raises(RecordError, match="not positive"):
        Record(output=np.zeros(4), kind=OutputKind.RATE, sample_interval=0.0)


def test_check_time_axis_interval() -> None:
    interval, problem = check_time_axis(np.arange(1000) * 0.001 + 5.0)
    assert problem is None and interval == pytest.approx(0.001, rel=1e-12)


def test_large_csv_reads_without_python_loop(tmp_path: Path) -> None:
    n = 200_000
    path = tmp_path / "big.csv"
    data = np.column_stack([np.arange(n) * 0.001, np.random.default_rng(0).normal(size=n)])
    np.savetxt(path, data, delimiter=",", header="time[s],rate[deg/h]", comments="", fmt="%.9f")
    record = read_record(path)
    assert record.size == n
    np.testing.assert_allclose(record.output, np.round(data[:, 1], 9) * DEG_H, rtol=1e-12)


def test_record_slice_keeps_time_and_series() -> None:
    record = Record(
        output=np.arange(10.0),
        kind=OutputKind.RATE,
        sample_interval=0.5,
        start=2.0,
        temperature=np.full(10, 300.0),
    )
    part = record.slice(4, 8)
    assert part.size == 4 and part.start == pytest.approx(4.0)
    np.testing.assert_allclose(part.time, [4.0, 4.5, 5.0, 5.5])
    assert part.temperature is not None and part.temperature.size == 4
    with pytest.raises(RecordError):
        record.slice(5, 20)


# --- CSV as Excel writes it ---------------------------------------------------------------

EXCEL_ROWS = [(0.0, 1.5), (0.1, 2.5), (0.2, -3.25)]


def _excel(path: Path, text: str, encoding: str = "utf-8") -> Path:
    path.write_bytes(text.replace("\n", "\r\n").encode(encoding))
    return path


def _assert_excel_rows(record: Record) -> None:
    assert record.sample_interval == pytest.approx(0.1)
    np.testing.assert_allclose(record.output, [r for _, r in EXCEL_ROWS] * np.array(DEG_H))


@pytest.mark.parametrize(
    ("name", "text"),
    [
        ("csv-utf8-bom", "\ufefftime[s],rate[deg/h]\n0,1.5\n0.1,2.5\n0.2,-3.25\n"),
        ("quoted", '"time[s]","rate[deg/h]"\n"0","1.5"\n"0.1","2.5"\n"0.2","-3.25"\n'),
        ("semicolon-decimal-comma", "\ufefftime[s];rate[deg/h]\n0;1,5\n0,1;2,5\n0,2;-3,25\n"),
        ("tab-decimal-comma", "time[s]\trate[deg/h]\n0\t1,5\n0,1\t2,5\n0,2\t-3,25\n"),
        ("sep-line", "sep=;\ntime[s];rate[deg/h]\n0;1.5\n0.1;2.5\n0.2;-3.25\n"),
        ("quoted-semicolon", '"time[s]";"rate[deg/h]"\n0;"1,5"\n0,1;"2,5"\n0,2;"-3,25"\n'),
    ],
)
def test_csv_variants_excel_writes_are_read(tmp_path: Path, name: str, text: str) -> None:
    _assert_excel_rows(read_record(_excel(tmp_path / f"{name}.csv", text)))


def test_csv_decimal_comma_between_comma_delimiters_is_refused(tmp_path: Path) -> None:
    error = error_of(_excel(tmp_path / "r.csv", "time[s],rate[deg/h]\n0,1,5\n0,1,2,5\n"))
    assert "decimal comma" in error.message and "';'" in (error.hint or "")
    assert str(error.where).endswith("r.csv:2")


def test_csv_utf16_is_refused_with_how_to_save(tmp_path: Path) -> None:
    path = _excel(tmp_path / "r.csv", "\ufefftime[s]\trate[deg/h]\n0\t1\n", encoding="utf-16-le")
    error = error_of(path)
    assert "UTF-16" in error.message and "CSV UTF-8" in (error.hint or "")


def test_csv_in_a_windows_code_page_is_refused_with_how_to_save(tmp_path: Path) -> None:
    path = _excel(tmp_path / "r.csv", "time[s];temperature[°C];rate[deg/h]\n0;20;1\n", "cp1252")
    error = error_of(path)
    assert "not UTF-8" in error.message and "CSV UTF-8" in (error.hint or "")


def test_csv_thousands_separator_names_the_cell(tmp_path: Path) -> None:
    error = error_of(_excel(tmp_path / "r.csv", "time[s];rate[deg/h]\n0;1.234,5\n0,1;2\n"))
    assert "row 1, column 'rate[deg/h]': '1.234,5' is not a number" in error.message
    assert str(error.where).endswith("r.csv:2:2")
