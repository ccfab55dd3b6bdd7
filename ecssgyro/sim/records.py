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
import zipfile
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import numpy.typing as npt

from ecssgyro.sim.engine import AxisOutput
from ecssgyro.units import from_si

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
        "valid": output.valid.astype(np.int64),
        "health": output.health.astype(np.int64),
        "mode": output.mode.astype(np.int64),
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


def write_npz(path: Path, data: Columns) -> None:
    """An NPZ record: one array per column, named like the CSV header, fixed timestamps."""
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_STORED) as archive:
        for name, values in data.items():
            buffer = io.BytesIO()
            np.lib.format.write_array(buffer, np.ascontiguousarray(values), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.external_attr = 0o644 << 16
            archive.writestr(info, buffer.getvalue())
