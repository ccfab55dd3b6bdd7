"""Write simulated outputs in the test-record contract: CSV and NPZ, byte-reproducible.

Columns (units in brackets, as the readers expect): ``time[s]`` (the gyro's time tag),
the measurement (``rate[<unit>]``, ``increment[<unit>]`` or ``cumulated_increment[<unit>]``),
``temperature[degC]``, ``valid``, ``health``, ``mode``, ``applied_rate[deg/s]`` and
``reference_time[s]`` (the true date, the external time reference of 5.4.4.3d). Rows while
the gyro is off are kept with mode 0 and valid 0, so every record is on one uniform grid.

Floats are written with 15 significant digits (the NPZ keeps every bit); the NPZ archive is
written with fixed zip timestamps so that the same arrays give the same bytes.
"""

from __future__ import annotations

import io
import shutil
import zipfile
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from ecssgyro.core.units import from_si
from ecssgyro.sim.engine import AxisOutput

Columns = dict[str, npt.NDArray[np.generic]]

_KELVIN_AT_0_DEGC = 273.15


def measurement_column(output_type: str, rate_unit: str, angle_unit: str) -> str:
    """Header of the measurement column for an output type."""
    if output_type == "rate":
        return f"rate[{rate_unit}]"
    return f"{output_type}[{angle_unit}]"


def columns(output: AxisOutput, output_type: str, rate_unit: str, angle_unit: str) -> Columns:
    """One record's columns in the users' units, in the contract's order."""
    if output_type == "rate":
        values = output.rate * from_si(1.0, rate_unit)
    elif output_type == "increment":
        values = output.increment * from_si(1.0, angle_unit)
    else:
        values = output.cumulated * from_si(1.0, angle_unit)
    return {
        "time[s]": output.time_tag,
        measurement_column(output_type, rate_unit, angle_unit): values,
        "temperature[degC]": output.temperature - _KELVIN_AT_0_DEGC,
        # the integer columns in the narrowest type that holds them: a day of records at
        # 50 Hz is a few GB, and the readers take any integer type
        "valid": output.valid.astype(np.int8),
        "health": output.health.astype(np.int32),
        "mode": output.mode.astype(np.int8),
        "applied_rate[deg/s]": output.applied_rate * from_si(1.0, "deg/s"),
        "reference_time[s]": output.reference_time,
    }


def _text(values: npt.NDArray[np.generic]) -> list[str]:
    if np.issubdtype(values.dtype, np.integer):
        return [str(v) for v in values.tolist()]
    return [f"{v:.15g}" for v in np.asarray(values, dtype=np.float64).tolist()]


def write_csv(path: Path, data: Columns, comments: Iterable[str] = ()) -> None:
    """A CSV record: ``#`` comment lines, a header with units, one row per sample."""
    text_columns = [_text(values) for values in data.values()]
    with path.open("w", encoding="utf-8", newline="\n") as handle:
        for comment in comments:
            handle.write(f"# {comment}\n")
        handle.write(",".join(data) + "\n")
        handle.writelines(",".join(row) + "\n" for row in zip(*text_columns, strict=True))


def _npy_header(dtype: np.dtype[Any], rows: int) -> bytes:
    """The .npy header of a 1-D array (format 1.0), as `numpy.save` writes it."""
    header = io.BytesIO()
    np.lib.format.write_array_header_1_0(
        header,
        {"descr": np.lib.format.dtype_to_descr(dtype), "fortran_order": False, "shape": (rows,)},
    )
    return header.getvalue()


def _entry(name: str, size: int) -> zipfile.ZipInfo:
    info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
    info.external_attr = 0o644 << 16
    info.file_size = size
    return info


def _pack_npz(path: Path, arrays: Iterable[tuple[str, npt.NDArray[np.generic]]]) -> None:
    """Store arrays as ``<name>.npy`` entries of an uncompressed zip with fixed timestamps."""
    block = 1 << 20
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_STORED) as archive:
        for name, values in arrays:
            header = _npy_header(values.dtype, values.size)
            with archive.open(_entry(name, len(header) + values.nbytes), "w") as handle:
                handle.write(header)
                for start in range(0, values.size, block):
                    handle.write(np.ascontiguousarray(values[start : start + block]).tobytes())


def write_npz(path: Path, data: Columns) -> None:
    """An NPZ record: one array per column, named like the CSV header, fixed timestamps."""
    _pack_npz(path, data.items())


class RecordWriter:
    """A record written chunk by chunk, so that a long one never sits whole in memory.

    CSV rows are appended as they come; each NPZ column is appended to a temporary ``.npy``
    file beside the record, and the columns are packed into the archive when it is closed.
    The files are byte for byte those that `write_csv` and `write_npz` give for the whole.
    """

    def __init__(
        self, stem: Path, formats: tuple[str, ...], rows: int, comments: Iterable[str] = ()
    ):
        self.stem, self.formats, self.rows = stem, formats, rows
        self.comments = list(comments)
        self.csv: io.TextIOWrapper | None = None
        self.parts: dict[str, tuple[Path, Any, int]] = {}  # name -> (file, handle, size)

    def append(self, data: Columns) -> None:
        """The next rows of every column."""
        if "csv" in self.formats:
            if self.csv is None:
                self.csv = self.stem.with_suffix(".csv").open("w", encoding="utf-8", newline="\n")
                for comment in self.comments:
                    self.csv.write(f"# {comment}\n")
                self.csv.write(",".join(data) + "\n")
            text_columns = [_text(values) for values in data.values()]
            self.csv.writelines(",".join(row) + "\n" for row in zip(*text_columns, strict=True))
        if "npz" in self.formats:
            if not self.parts:
                for number, (name, values) in enumerate(data.items()):
                    part = self.stem.with_name(f".{self.stem.name}.{number}.npy")
                    handle = part.open("wb")
                    header = _npy_header(values.dtype, self.rows)
                    handle.write(header)
                    size = len(header) + self.rows * values.dtype.itemsize
                    self.parts[name] = (part, handle, size)
            for name, values in data.items():
                self.parts[name][1].write(np.ascontiguousarray(values).tobytes())

    def close(self) -> list[Path]:
        """Finish the files; returns them."""
        out = []
        if self.csv is not None:
            self.csv.close()
            out.append(self.stem.with_suffix(".csv"))
        if self.parts:
            path = self.stem.with_suffix(".npz")
            with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_STORED) as archive:
                for name, (part, handle, size) in self.parts.items():
                    handle.close()
                    with part.open("rb") as source, archive.open(_entry(name, size), "w") as sink:
                        shutil.copyfileobj(source, sink, 1 << 20)
                    part.unlink()
            self.parts = {}
            out.append(path)
        return out
