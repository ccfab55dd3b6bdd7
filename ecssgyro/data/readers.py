"""Read a gyro test record from CSV, NPY, NPZ or HDF5 into a `Record` (SI inside).

The file contract is the one of the test-record convention: columns named ``time[s]``,
``rate[deg/h]`` (or ``increment[arcsec]``, ``cumulated_increment[arcsec]``),
``temperature[degC]``, ``valid``, ``health``, ``applied_rate[deg/s]``, ``mode``,
``reference_time[s]``; CSV comment lines start with ``#``. A bare 1-D ``.npy`` array is one
output column whose unit and sample rate come from the caller. Bad input ends in one
`RecordError` line that names the row and column; time problems (gap, backwards step,
non-uniform sampling) are reported with their position and never interpolated away.
"""

from __future__ import annotations

import codecs
import contextlib
import csv
import io
import math
import re
import zipfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import numpy as np
import numpy.typing as npt

from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import Location, RecordError, UnitError, excerpt
from ecssgyro.core.units import DIMENSIONS, parse_unit, si_value, ureg
from ecssgyro.data.digest import sha256_of
from ecssgyro.data.hdf5_check import check_hdf5_structure
from ecssgyro.data.record import (
    OutputKind,
    Record,
    check_time_axis,
    unwrap_counter,
)
from ecssgyro.data.remote import DigestingFile, is_url, open_url, url_suffix

__all__ = ["read_record"]

_HEADER = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_\-. ]*?)\s*(?:\[([^\]]*)\])?\s*$")

#: The columns the convention knows, with the dimension of their unit (None: a plain number).
_KNOWN: dict[str, str | None] = {
    "time": "time",
    "rate": "angular rate",
    "increment": "angle",
    "cumulated_increment": "angle",
    "temperature": "temperature",
    "valid": None,
    "health": None,
    "applied_rate": "angular rate",
    "mode": None,
    "reference_time": "time",
}
_OUTPUT_NAMES = ("rate", "increment", "cumulated_increment")
_CHUNK = 1 << 22


@dataclass(frozen=True)
class _Column:
    header: str
    name: str
    unit: str | None
    position: int  # 0-based column index in the file (CSV) or listing order


class _Source:
    """A record file as the readers see it: a local path, or a URL read through fsspec
    (`data.remote`), whose SHA-256 is told to `digest` once the reading is done."""

    def __init__(
        self,
        name: str,
        *,
        local: Path | None = None,
        remote: DigestingFile | None = None,
        digest: Callable[[str], None] | None = None,
    ) -> None:
        self.name = name
        self.local = local
        self.remote = remote
        self._digest = digest

    def __str__(self) -> str:
        return self.name

    @property
    def suffix(self) -> str:
        return self.local.suffix if self.local is not None else url_suffix(self.name)

    def open(
        self,
        mode: str = "r",
        *,
        encoding: str | None = None,
        errors: str | None = None,
        newline: str | None = None,
    ) -> IO[Any]:
        """Like `Path.open`; a URL's every opening reads the one remote file from its start."""
        if self.local is not None:
            return self.local.open(mode, encoding=encoding, errors=errors, newline=newline)
        assert self.remote is not None
        binary = self.remote.view()
        if "b" in mode:
            return binary
        return io.TextIOWrapper(binary, encoding=encoding, errors=errors, newline=newline)

    def finish(self) -> None:
        """Tell the digest of a URL, once: what the reader skipped is read now."""
        if self.remote is not None and self._digest is not None:
            tell, self._digest = self._digest, None
            tell(self.remote.sha256())


class _Table:
    """The columns of one file, read on demand; knows how to name a row for messages."""

    def __init__(
        self,
        path: _Source,
        columns: list[_Column],
        load: Callable[[_Column], npt.NDArray[Any]],
        locate_row: Callable[[int], Location] | None = None,
        close: Callable[[], None] = lambda: None,
    ) -> None:
        self.path = path
        self.columns = columns
        self._load = load
        self._locate_row = locate_row
        self.close = close

    def find(self, name: str) -> _Column | None:
        for column in self.columns:
            if name in (column.name, column.header):
                return column
        return None

    def load(self, column: _Column) -> npt.NDArray[Any]:
        return self._load(column)

    def where(self, row: int, column: _Column | None = None) -> Location:
        """The place of a 0-based data row: a file line for CSV, the sample index otherwise."""
        if self._locate_row is not None:
            location = self._locate_row(row)
            col = None if column is None else column.position + 1
            return Location(location.file, location.line, col)
        return Location(str(self.path))

    def row_words(self, row: int, column: _Column | None = None) -> str:
        """'row 12, column rate[deg/h]' for messages."""
        text = f"row {row + 1}" if self._locate_row is not None else f"sample {row}"
        return text + (f", column {excerpt(column.header)}" if column is not None else "")


def _parse_header(header: str, position: int, where: Location) -> _Column:
    match = _HEADER.match(header)
    if match is None:
        raise RecordError(
            f"column header {excerpt(header)} is not of the form name[unit]",
            where=where,
            hint="write e.g. time[s], rate[deg/h]",
        )
    name, unit = match.group(1).strip(), match.group(2)
    return _Column(header.strip(), name, unit.strip() if unit is not None else None, position)


# --- CSV ---------------------------------------------------------------------------------
#
# Read as Excel writes it: "CSV UTF-8" starts with a byte-order mark, headers may be quoted,
# and in locales with a decimal comma the columns are separated by ';' (or a tab) and the
# values read 0,01. A `sep=;` first line, which Excel honours, declares the delimiter. What
# cannot be read unambiguously (UTF-16, a Windows code page, a decimal comma between comma
# delimiters) is refused with the way to save the file instead.

_DELIMITERS = (",", ";", "\t")
_ENCODING = "utf-8-sig"  # reads plain UTF-8 as well, and drops Excel's byte-order mark


@dataclass(frozen=True)
class _CsvLayout:
    header_line: int  # 1-based line number of the header row
    delimiter: str
    decimal_comma: bool
    headers: list[str]


def _csv_refusal(path: _Source, message: str, line: int | None = None) -> RecordError:
    return RecordError(
        message,
        where=Location(str(path), line),
        hint="save it from Excel as 'CSV UTF-8 (Comma delimited)', or as UTF-8 text",
    )


def _csv_layout(path: _Source) -> _CsvLayout:
    """Where the header is, how cells are separated, and whether values use a decimal comma."""
    with path.open("rb") as raw:
        start = raw.read(4)
    if start.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        raise _csv_refusal(path, "the CSV file is UTF-16 text (Excel's 'Unicode Text')")
    declared: str | None = None
    header: tuple[int, str] | None = None
    with path.open("r", encoding=_ENCODING, newline="") as handle:
        try:
            for number, line in enumerate(handle, start=1):
                stripped = line.strip()
                if not stripped or stripped.startswith("#"):
                    continue
                if header is None and declared is None and stripped.lower().startswith("sep="):
                    declared = stripped[4:5] or ","
                    continue
                if header is None:
                    header = (number, stripped)
                    continue
                return _layout_from(path, header, declared, stripped)
        except UnicodeDecodeError as exc:
            raise _csv_refusal(
                path,
                f"the CSV file is not UTF-8 text (byte {exc.start} of a line: "
                "Excel's plain 'CSV' writes the Windows code page)",
            ) from None
    if header is None:
        raise RecordError(
            "the CSV file has no header row",
            where=Location(str(path)),
            hint="add e.g. time[s],rate[deg/h]",
        )
    return _layout_from(path, header, declared, None)


def _cells(line: str, delimiter: str) -> list[str]:
    """The cells of one line, quotes read as Excel writes them; a cell longer than the csv
    module's field limit is split plainly, for the header check to quote as an excerpt."""
    try:
        return next(csv.reader([line], delimiter=delimiter))
    except csv.Error:
        return line.split(delimiter)


def _layout_from(
    path: _Source, header: tuple[int, str], declared: str | None, first_row: str | None
) -> _CsvLayout:
    number, text = header
    if declared is not None:
        delimiter = declared
    else:
        counts = {d: text.count(d) for d in _DELIMITERS}
        delimiter = max(_DELIMITERS, key=lambda d: counts[d]) if any(counts.values()) else ","
    headers = [cell.strip() for cell in _cells(text, delimiter)]
    decimal_comma = delimiter != "," and first_row is not None and "," in first_row
    if delimiter == "," and first_row is not None:
        cells = _cells(first_row, ",")
        if len(cells) > len(headers) and len(headers) > 1:
            raise RecordError(
                f"row 1 has {len(cells)} cells, the header has {len(headers)}: "
                "are the values written with a decimal comma?",
                where=Location(str(path), number + 1),
                hint="with a decimal comma, separate the columns with ';' "
                "(Excel does so in such locales)",
            )
    return _CsvLayout(number, delimiter, decimal_comma, headers)


def _data_lines(path: _Source, header_line: int) -> Iterator[tuple[int, str]]:
    """(line number, text) of each data line after the header; the slow path for messages."""
    with path.open("r", encoding=_ENCODING, errors="replace") as handle:
        for number, line in enumerate(handle, start=1):
            if number <= header_line:
                continue
            stripped = line.strip()
            if stripped and not stripped.startswith("#"):
                yield number, stripped


def _number_lines(path: _Source, layout: _CsvLayout) -> Iterator[str]:
    """The data lines with a decimal comma turned into a point, for numpy's parser."""
    with path.open("r", encoding=_ENCODING) as handle:
        for number, line in enumerate(handle, start=1):
            if number > layout.header_line:
                yield line.replace(",", ".")


def _csv_first_bad_cell(path: _Source, layout: _CsvLayout) -> RecordError:
    """Find the first cell numpy could not read and say where it is, in one line."""
    headers = layout.headers
    for row, (number, text) in enumerate(_data_lines(path, layout.header_line)):
        cells = _cells(text, layout.delimiter)
        if len(cells) != len(headers):
            missing = len(cells) < len(headers)
            return RecordError(
                f"row {row + 1} has {len(cells)} cells, the header has {len(headers)}"
                + (f" (column '{headers[len(cells)]}' is missing)" if missing else ""),
                where=Location(str(path), number),
                hint="every row needs one value per header column",
            )
        for position, cell in enumerate(cells):
            value = cell.strip()
            if not value:
                return RecordError(
                    f"row {row + 1}, column '{headers[position]}': empty cell",
                    where=Location(str(path), number, position + 1),
                    hint="fill the cell or cut the record before this row",
                )
            try:
                float(value.replace(",", ".") if layout.decimal_comma else value)
            except ValueError:
                return RecordError(
                    f"row {row + 1}, column '{headers[position]}': '{value}' is not a number",
                    where=Location(str(path), number, position + 1),
                    hint="write plain numbers, without thousands separators; "
                    "units belong in the header, e.g. rate[deg/h]",
                )
    return RecordError("the CSV file cannot be read as numbers", where=Location(str(path)))


def _loadtxt(source: Any, layout: _CsvLayout) -> npt.NDArray[np.float64]:
    return np.loadtxt(
        source,
        delimiter=layout.delimiter,
        comments="#",
        skiprows=0 if layout.decimal_comma else layout.header_line,
        dtype=np.float64,
        ndmin=2,
        encoding=_ENCODING,
        quotechar='"',
    )


def _csv_table(path: _Source) -> _Table:
    layout = _csv_layout(path)
    columns = [
        _parse_header(header, i, Location(str(path), layout.header_line, i + 1))
        for i, header in enumerate(layout.headers)
    ]
    loaded: dict[int, npt.NDArray[np.float64]] = {}

    def load_all() -> None:
        source: Any = _number_lines(path, layout) if layout.decimal_comma else path.local
        try:
            with contextlib.ExitStack() as stack:
                if source is None:  # a URL: one pass over the remote file
                    source = stack.enter_context(path.open("r", encoding=_ENCODING))
                data = _loadtxt(source, layout)
        except ValueError:
            raise _csv_first_bad_cell(path, layout) from None
        if data.shape[1] != len(layout.headers):
            raise _csv_first_bad_cell(path, layout)
        for i in range(len(layout.headers)):
            loaded[i] = np.ascontiguousarray(data[:, i])

    def load(column: _Column) -> npt.NDArray[np.float64]:
        if not loaded:
            load_all()
        return loaded[column.position]

    def locate_row(row: int) -> Location:
        for index, (number, _) in enumerate(_data_lines(path, layout.header_line)):
            if index == row:
                return Location(str(path), number)
        return Location(str(path))

    return _Table(path, columns, load, locate_row)


# --- NPY, NPZ, HDF5 -----------------------------------------------------------------------


def _named_table(
    path: _Source,
    names: list[str],
    fetch: Callable[[str], npt.NDArray[Any]],
    close: Callable[[], None] = lambda: None,
) -> _Table:
    columns = [_parse_header(name, i, Location(str(path))) for i, name in enumerate(names)]

    def load(column: _Column) -> npt.NDArray[Any]:
        array = fetch(column.header)
        if array.ndim != 1:
            raise RecordError(
                f"array {excerpt(column.header)} has shape {array.shape}; one dimension is "
                "expected",
                where=Location(str(path)),
                hint="store one 1-D array per column",
            )
        return array

    return _Table(path, columns, load, close=close)


def _npz_table(path: _Source) -> _Table:
    handle = path.open("rb")  # numpy leaves its own handle open when the zip is damaged
    try:
        archive = np.load(handle, allow_pickle=False)
        names = list(archive.files)
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as error:
        handle.close()
        raise _unreadable(path, "an NPZ archive", error) from None
    if not isinstance(archive, np.lib.npyio.NpzFile):  # a .npy behind an .npz suffix
        handle.close()
        raise RecordError(
            "not an NPZ archive", where=Location(str(path)), hint="give a file saved by savez"
        )

    loaded: dict[str, npt.NDArray[Any]] = {}

    def fetch(name: str) -> npt.NDArray[Any]:
        if name in loaded:
            return loaded[name]
        _check_npz_member(archive, name, path)
        try:
            return np.asarray(archive[name])
        except _ZIP_ERRORS as error:
            raise _unreadable(path, f"array {excerpt(name)}", error) from None

    def close() -> None:
        archive.close()
        handle.close()

    try:
        if path.remote is not None:  # a URL: every array in file order, one pass in all
            members = archive.zip
            assert members is not None
            for name in sorted(names, key=lambda n: members.getinfo(f"{n}.npy").header_offset):
                loaded[name] = fetch(name)
        return _named_table(path, names, fetch, close)
    except RecordError:
        close()
        raise


#: What zipfile raises on a damaged entry: a flipped flag bit reads as encryption
#: (RuntimeError) or as an unsupported compression (NotImplementedError).
_ZIP_ERRORS = (
    OSError,
    ValueError,
    EOFError,
    KeyError,
    zipfile.BadZipFile,
    RuntimeError,
    NotImplementedError,
)


def _check_npz_member(archive: Any, name: str, path: _Source) -> None:
    """Refuse an array whose header claims more data than its entry holds, or Python objects,
    before numpy allocates what the header claims (a header can claim terabytes)."""
    try:
        info = archive.zip.getinfo(f"{name}.npy")
        with archive.zip.open(info) as member:
            version = np.lib.format.read_magic(member)
            read = (
                np.lib.format.read_array_header_1_0
                if version == (1, 0)
                else np.lib.format.read_array_header_2_0
            )
            shape, _, dtype = read(member)
            header = member.tell()
    except _ZIP_ERRORS as error:
        raise _unreadable(path, f"array {excerpt(name)}", error) from None
    if dtype.hasobject:
        raise RecordError(
            f"array {excerpt(name)} holds Python objects, not numbers",
            where=Location(str(path)),
            hint="store numeric arrays; ecssgyro never unpickles a record",
        )
    claimed = math.prod(shape) * dtype.itemsize
    if claimed > info.file_size - header:
        raise RecordError(
            f"array {excerpt(name)} claims {math.prod(shape)} values, but its entry holds "
            f"{info.file_size - header} bytes",
            where=Location(str(path)),
            hint="the file is truncated or damaged; write it again",
        )


def _unreadable(path: _Source, what: str, error: BaseException) -> RecordError:
    reason = str(error).split(". ")[0] or type(error).__name__
    return RecordError(
        f"cannot read {what}: {excerpt(reason, 80)}",
        where=Location(str(path)),
        hint="the file is damaged, truncated or not of its format; write it again",
    )


def _hdf5_table(path: _Source) -> _Table:
    try:
        import h5py
    except ImportError:
        raise RecordError(
            f"reading HDF5 file '{path}' needs h5py, which is not installed",
            where=Location(str(path)),
            hint="pip install 'ecssgyro[hdf5]'",
        ) from None
    if path.local is not None:  # damaged structure can hang or crash libhdf5: a child reads first
        check_hdf5_structure(path.local)
    try:
        handle = h5py.File(path.local or path.open("rb"), "r")
    except OSError as exc:
        raise RecordError(f"cannot open HDF5 file: {exc}", where=Location(str(path))) from None
    # A '/' in 'rate[deg/h]' makes h5py nest a group; the full dataset path gives the header
    # back. A dataset may instead carry its unit in a 'unit' (or 'units') attribute.
    names: list[str] = []

    def collect(name: str, item: Any) -> None:
        if isinstance(item, h5py.Dataset):
            unit = item.attrs.get("unit", item.attrs.get("units"))
            if unit is not None and "[" not in name:
                unit_text = unit.decode() if isinstance(unit, bytes) else str(unit)
                names.append(f"{name}[{unit_text}]")
                paths[names[-1]] = name
            else:
                names.append(name)
                paths[name] = name

    paths: dict[str, str] = {}
    try:
        handle.visititems(collect)
    except (OSError, KeyError, ValueError, TypeError, RuntimeError) as error:
        handle.close()
        raise _unreadable(path, "the HDF5 file", error) from None

    def fetch(name: str) -> npt.NDArray[Any]:
        try:
            return np.asarray(handle[paths[name]][()])
        except (OSError, KeyError, ValueError, TypeError, RuntimeError) as error:
            raise _unreadable(path, f"dataset {excerpt(name)}", error) from None

    try:
        return _named_table(path, names, fetch, handle.close)
    except RecordError:
        handle.close()
        raise


def _npy_table(path: _Source, column: str | None) -> _Table:
    try:
        if path.local is not None:
            array = np.load(path.local, mmap_mode="r", allow_pickle=False)
        else:  # a URL: read once in blocks (numpy reads a non-file in chunks)
            with path.open("rb") as handle:
                array = np.load(handle, allow_pickle=False)
    except (ValueError, EOFError, OSError) as error:
        raise _unreadable(path, "the .npy file", error) from None
    if not isinstance(array, np.ndarray):  # an archive behind a .npy suffix
        array.close()
        raise RecordError(
            "not an NPY array", where=Location(str(path)), hint="give a file saved by numpy.save"
        )
    if array.dtype.names:
        fields = list(array.dtype.names)
        return _named_table(path, fields, lambda name: array[name])
    if array.ndim != 1:
        raise RecordError(
            f"the .npy array has shape {array.shape}; a bare array must be one-dimensional",
            where=Location(str(path)),
            hint="save one output column per file, or use .npz with named columns",
        )
    # The kind follows the unit (rate or increment) unless --column names it.
    name = column or "output"
    return _Table(path, [_Column(name, name, None, 0)], lambda _: array)


# --- conversion to SI ---------------------------------------------------------------------


def _affine_to_si(
    unit_text: str, dimension: str, where: Location, header: str
) -> tuple[float, float]:
    """(scale, offset) with SI = scale * value + offset, for the unit of one column."""
    try:
        unit = parse_unit(unit_text)
    except UnitError as exc:
        raise RecordError(
            f"column {excerpt(header)}: {exc.message}", where=where, hint=exc.hint
        ) from None
    expected = DIMENSIONS[dimension]
    if ureg.Quantity(1.0, unit).dimensionality != expected.dimensionality:
        raise RecordError(
            f"column {excerpt(header)}: unit {excerpt(unit_text)} is not {_article(dimension)}",
            where=where,
            hint=f"write e.g. {_example_unit(dimension)}",
        )
    target = ureg.Unit(expected.si_unit)
    zero = float(ureg.Quantity(0.0, unit).to(target).magnitude)
    one = float(ureg.Quantity(1.0, unit).to(target).magnitude)
    return one - zero, zero


def _example_unit(dimension: str) -> str:
    return DIMENSIONS[dimension].example.split(" ", 1)[1]


def _article(noun: str) -> str:
    return f"an {noun}" if noun[:1] in "aeiou" else f"a {noun}"


def _to_si(array: npt.NDArray[Any], scale: float, offset: float) -> FloatArray:
    """Convert in chunks so that a memory-mapped file is never copied twice."""
    if array.dtype == np.float64 and scale == 1.0 and offset == 0.0:
        return array  # a memory map stays one
    out = np.empty(array.shape[0], dtype=np.float64)
    for begin in range(0, array.shape[0], _CHUNK):
        chunk = np.asarray(array[begin : begin + _CHUNK], dtype=np.float64)
        np.multiply(chunk, scale, out=out[begin : begin + _CHUNK])
        if offset:
            out[begin : begin + _CHUNK] += offset
    return out


def _check_finite(table: _Table, column: _Column, values: npt.NDArray[Any]) -> None:
    if values.dtype.kind not in "fc":
        return
    for begin in range(0, values.shape[0], _CHUNK):
        bad = np.flatnonzero(~np.isfinite(values[begin : begin + _CHUNK]))
        if bad.size:
            row = begin + int(bad[0])
            raise RecordError(
                f"{table.row_words(row, column)}: {values[row]} is not a finite number",
                where=table.where(row, column),
                hint="cut the record before the bad sample; ecssgyro never fills gaps",
            )


def _numeric(table: _Table, column: _Column, unit: str | None, dimension: str) -> FloatArray:
    if unit is None:
        raise RecordError(
            f"column {excerpt(column.header)} has no unit",
            where=Location(str(table.path)),
            hint=f"write it in the header, e.g. {column.name}[{_example_unit(dimension)}]",
        )
    scale, offset = _affine_to_si(unit, dimension, Location(str(table.path)), column.header)
    raw = table.load(column)
    if raw.dtype.kind not in "fiu":
        raise RecordError(
            f"column {excerpt(column.header)} is not numeric ({raw.dtype})",
            where=Location(str(table.path)),
        )
    _check_finite(table, column, raw)
    return _to_si(raw, scale, offset)


def _integers(table: _Table, column: _Column) -> npt.NDArray[np.int64]:
    raw = table.load(column)
    _check_finite(table, column, raw)
    values = np.asarray(raw)
    if values.dtype.kind == "f":
        fractional = np.flatnonzero(values != np.round(values))
        if fractional.size:
            row = int(fractional[0])
            raise RecordError(
                f"{table.row_words(row, column)}: {values[row]} is not an integer",
                where=table.where(row, column),
                hint=f"'{column.name}' holds integer codes",
            )
    return values.astype(np.int64)


# --- the reader ----------------------------------------------------------------------------


def _table(path: _Source, column: str | None) -> _Table:
    suffix = path.suffix.lower()
    if suffix in (".csv", ".txt", ".tsv"):
        return _csv_table(path)
    if suffix == ".npy":
        return _npy_table(path, column)
    if suffix == ".npz":
        return _npz_table(path)
    if suffix in (".h5", ".hdf5", ".hdf"):
        return _hdf5_table(path)
    raise RecordError(
        f"unknown record format '{suffix or path.name}'",
        where=Location(str(path)),
        hint="use .csv, .npy, .npz or .h5",
    )


def _output_kind(name: str, dimension_of_unit: str) -> OutputKind:
    if name in _OUTPUT_NAMES:
        return OutputKind(name)
    if dimension_of_unit == "angular rate":
        return OutputKind.RATE
    return OutputKind.CUMULATED_INCREMENT if "cumulated" in name else OutputKind.INCREMENT


def _choose_output(table: _Table, column: str | None) -> _Column:
    if column is not None:
        found = table.find(column)
        if found is None:
            names = ", ".join(excerpt(c.header) for c in table.columns[:12])
            raise RecordError(
                f"no column {excerpt(column)} in the record (it has: {names})",
                where=Location(str(table.path)),
                hint="choose one of these names as the output column",
                setting="column",
            )
        return found
    outputs = [c for c in table.columns if c.name in _OUTPUT_NAMES]
    if len(outputs) == 1:
        return outputs[0]
    if not outputs:
        others = [c for c in table.columns if c.name not in _KNOWN]
        if len(others) == 1:
            return others[0]
        names = ", ".join(excerpt(c.header) for c in table.columns[:12])
        raise RecordError(
            "the record has no output column rate, increment or cumulated_increment"
            f" (it has: {names})",
            where=Location(str(table.path)),
            hint="name the output column rate[deg/h], or choose the output column",
            setting="column",
        )
    raise RecordError(
        f"the record has several output columns ({', '.join(c.header for c in outputs)})",
        where=Location(str(table.path)),
        hint="choose the output column",
        setting="column",
    )


def _output_dimension(unit_text: str, header: str, path: _Source) -> str:
    try:
        unit = parse_unit(unit_text)
    except UnitError as exc:
        raise RecordError(
            f"column {excerpt(header)}: {exc.message}", where=Location(str(path)), hint=exc.hint
        ) from None
    dims = ureg.Quantity(1.0, unit).dimensionality
    for name in ("angular rate", "angle"):
        if dims == DIMENSIONS[name].dimensionality:
            return name
    raise RecordError(
        f"column {excerpt(header)}: unit {excerpt(unit_text)} is neither an angular rate "
        "nor an angle",
        where=Location(str(path)),
        hint="write e.g. rate[deg/h] or increment[arcsec]",
    )


def _sample_rate_si(sample_rate: float | str | None) -> float | None:
    if sample_rate is None:
        return None
    value = (
        si_value(sample_rate, "frequency") if isinstance(sample_rate, str) else float(sample_rate)
    )
    if not (math.isfinite(value) and value > 0.0):
        raise RecordError(
            f"sample rate {sample_rate!r} is not positive",
            hint="give the sample rate, e.g. 100Hz",
            setting="sample_rate",
        )
    return value


def _time_axis(
    table: _Table, sample_rate: float | None, max_jitter: float
) -> tuple[float, FloatArray | None]:
    """The sample interval and the timestamps (None when the file has no time column)."""
    time_column = table.find("time")
    if time_column is None:
        if sample_rate is None:
            raise RecordError(
                "the record has no time column and no sample rate was given",
                where=Location(str(table.path)),
                hint="add a time[s] column or give the sample rate",
                setting="sample_rate",
            )
        return 1.0 / sample_rate, None
    time = _numeric(table, time_column, time_column.unit, "time")
    interval, problem = check_time_axis(time, max_jitter=max_jitter)
    if problem is not None:
        at = time[problem.index]
        what = {
            "non-monotonic": f"time goes backwards by {-problem.step:.6g} s",
            "gap": f"time gap of {problem.step:.6g} s (nominal step {interval:.6g} s)",
            "non-uniform": f"non-uniform sampling, step {problem.step:.6g} s"
            f" (nominal {interval:.6g} s)",
        }[problem.kind]
        more = f"; {problem.count} such places in all" if problem.count > 1 else ""
        raise RecordError(
            f"{table.row_words(problem.index, time_column)}: {what} at t = {at:.9g} s{more}",
            where=table.where(problem.index, time_column),
            hint="analyse the uniform parts separately; ecssgyro never interpolates",
        )
    if sample_rate is not None and abs(interval * sample_rate - 1.0) > max_jitter:
        raise RecordError(
            f"the time column gives {1.0 / interval:.6g} Hz"
            f" but the sample rate given says {sample_rate:.6g} Hz",
            where=Location(str(table.path)),
            hint="give no sample rate when the record has a time column",
            setting="sample_rate",
        )
    return interval, time


def read_record(
    path: str | Path,
    *,
    column: str | None = None,
    sample_rate: float | str | None = None,
    unit: str | None = None,
    counter_modulus: float | None = None,
    max_jitter: float = 0.01,
    digest: Callable[[str], None] | None = None,
) -> Record:
    """Read one channel of a test record into SI units.

    `column` picks the output column (name or full header); `sample_rate` (Hz, or text such as
    ``'100Hz'``) and `unit` (e.g. ``'deg/h'``) serve files without a time column or header
    units, such as a bare ``.npy``. `counter_modulus` (rad) is the wrap of a cumulated-increment
    counter; without it the wrap is estimated from the jumps. `max_jitter` is the tolerated
    relative wander of the time step.

    `path` may be an fsspec URL (``s3://bucket/record.npz``), read in blocks. `digest`, if
    given, hears the SHA-256 of the file's bytes: before the contents are read for a local
    file, once they are (before any error about them) for a URL.
    """
    if digest is None and isinstance(path, str) and is_url(path):
        digest = _ignore
    with _opened(path, digest) as source:
        try:
            table = _table(source, column)
            try:
                return _record_from(
                    table, source, column, unit, sample_rate, counter_modulus, max_jitter
                )
            finally:
                table.close()
        except RecordError:
            source.finish()  # a file that changed says so before its contents are blamed
            raise
        finally:
            source.finish()


def _ignore(_: str) -> None:
    """A digest nobody asked for."""


@contextlib.contextmanager
def _opened(path: str | Path, digest: Callable[[str], None] | None) -> Iterator[_Source]:
    """The source of `read_record`: a local file, checked to exist and hashed first when a
    digest is asked for; or a URL, hashed while it is read."""
    if isinstance(path, str) and is_url(path):
        remote = open_url(path)
        source = _Source(path, remote=remote, digest=digest)
        try:
            yield source
        finally:
            remote.close()
        return
    local = Path(path)
    if not local.is_file():
        raise RecordError(
            f"record file '{local}' not found", where=Location(str(local)), hint="check the path"
        )
    if digest is not None:
        digest(sha256_of(local))
    yield _Source(str(local), local=local)


def _record_from(
    table: _Table,
    path: _Source,
    column: str | None,
    unit: str | None,
    sample_rate: float | str | None,
    counter_modulus: float | None,
    max_jitter: float,
) -> Record:
    """The record of an open table (see `read_record`)."""
    output_column = _choose_output(table, column)
    output_unit = unit or output_column.unit
    if output_unit is None:
        raise RecordError(
            f"the output column {excerpt(output_column.header)} has no unit",
            where=Location(str(path)),
            hint="give the output unit, e.g. deg/h, or write rate[deg/h] in the header",
            setting="unit",
        )
    dimension = _output_dimension(output_unit, output_column.header, path)
    kind = _output_kind(output_column.name, dimension)
    interval, timestamps = _time_axis(table, _sample_rate_si(sample_rate), max_jitter)
    output = _numeric(table, output_column, output_unit, dimension)
    if kind is OutputKind.CUMULATED_INCREMENT:
        output = unwrap_counter(output, counter_modulus)

    def optional(name: str, dim: str) -> FloatArray | None:
        found = table.find(name)
        return None if found is None else _numeric(table, found, found.unit, dim)

    def optional_int(name: str) -> npt.NDArray[np.int64] | None:
        found = table.find(name)
        return None if found is None else _integers(table, found)

    valid_codes = optional_int("valid")
    valid = None
    if valid_codes is not None:
        valid_column = table.find("valid")
        wrong = np.flatnonzero((valid_codes != 0) & (valid_codes != 1))
        if wrong.size:
            row = int(wrong[0])
            raise RecordError(
                f"{table.row_words(row, valid_column)}: {valid_codes[row]} is not 0 or 1",
                where=table.where(row, valid_column),
                hint="the valid flag is 1 for a valid sample, 0 otherwise",
            )
        valid = valid_codes.astype(bool)
    return Record(
        output=output,
        kind=kind,
        sample_interval=interval,
        start=float(timestamps[0]) if timestamps is not None else 0.0,
        timestamps=timestamps,
        temperature=optional("temperature", "temperature"),
        valid=valid,
        health=optional_int("health"),
        applied_rate=optional("applied_rate", "angular rate"),
        mode=optional_int("mode"),
        reference_time=optional("reference_time", "time"),
        source=str(path),
        column=output_column.header,
    )
