"""Records where clusters keep them: fsspec URLs (s3://, file://, ...) read in blocks.

A record named by a URL is read through fsspec (s3fs for S3), never copied whole to a local
file first. Its SHA-256 is taken while the bytes go by: `DigestingFile` hashes every byte the
reader reads in file order, steps over small gaps the reader skips (zip headers), and at the
end reads only what the reader never asked for (the zip directory at the end of an NPZ).
Storage options (an S3 endpoint, credentials) come from fsspec's own configuration, e.g.
`FSSPEC_S3_ENDPOINT_URL` in the environment, so a campaign names a record and nothing else.
fsspec is imported only when a URL is met.
"""

from __future__ import annotations

import hashlib
import io
import re
from typing import TYPE_CHECKING, Any

from ecssgyro.core.errors import Location, RecordError, excerpt

if TYPE_CHECKING:
    from _typeshed import WriteableBuffer

_URL = re.compile(r"^[A-Za-z][A-Za-z0-9+.\-]*://")
#: Bytes read ahead to keep the digest going over a gap the reader skipped.
_GAP = 1 << 16
_BLOCK = 1 << 22


def is_url(name: str) -> bool:
    """True for 'scheme://...': a record that fsspec reads, not a local path."""
    return _URL.match(name) is not None


def url_suffix(url: str) -> str:
    """'.npz' of 's3://bucket/a/b.npz?versionId=1'."""
    path = url.split("?", 1)[0].rstrip("/")
    name = path.rsplit("/", 1)[-1]
    return "." + name.rsplit(".", 1)[1] if "." in name else ""


def unreachable(url: str, error: BaseException) -> RecordError:
    """The one line for a record the storage does not give."""
    if isinstance(error, FileNotFoundError):
        what = "not found"
    elif isinstance(error, PermissionError):
        what = "access denied"
    elif isinstance(error, ImportError):
        return RecordError(
            f"the record cannot be read: {excerpt(error, 120)}",
            where=Location(url),
            hint="install the fsspec package of that storage on every machine that reads it",
        )
    else:
        what = f"{type(error).__name__}: {excerpt(error, 120)}"
    return RecordError(
        f"the record cannot be read ({what})",
        where=Location(url),
        hint="check the URL, and that the storage is reachable with its credentials from "
        "where the records are read (every cluster worker); nothing was written",
    )


def open_url(url: str) -> DigestingFile:
    """The record at `url`, open for reading; its SHA-256 builds as it is read."""
    try:
        import fsspec

        storage, path = fsspec.core.url_to_fs(url)
        handle = storage.open(path, "rb", block_size=_BLOCK)
    except Exception as error:  # any failure to reach the bytes is an unreachable record
        raise unreachable(url, error) from None
    return DigestingFile(handle, url)


class DigestingFile(io.RawIOBase):
    """A seekable binary file that hashes its bytes in file order as they are read."""

    def __init__(self, handle: Any, name: str) -> None:
        super().__init__()
        self._handle = handle
        self.name = name
        self._sha = hashlib.sha256()
        self._hashed = 0  # bytes [0, _hashed) are in the digest
        self.delivered = 0  # bytes handed to the reader, re-reads counted

    def readable(self) -> bool:
        return True

    def seekable(self) -> bool:
        return True

    def seek(self, offset: int, whence: int = io.SEEK_SET) -> int:
        return int(self._call(self._handle.seek, offset, whence))

    def tell(self) -> int:
        return int(self._call(self._handle.tell))

    def readinto(self, buffer: WriteableBuffer) -> int:
        view = memoryview(buffer).cast("B")
        position = self.tell()
        if self._hashed < position <= self._hashed + _GAP:
            self._call(self._handle.seek, self._hashed)
            self._take(self._call(self._handle.read, position - self._hashed))
        data = self._call(self._handle.read, len(view))
        view[: len(data)] = data
        self.delivered += len(data)
        if position <= self._hashed < position + len(data):
            self._sha.update(data[self._hashed - position :])
            self._hashed = position + len(data)
        return len(data)

    @property
    def fetched(self) -> int:
        """Bytes fetched from the storage (fsspec's block cache serves the re-reads), for
        the benchmarks; what was handed on where the storage does not count."""
        cache = getattr(self._handle, "cache", None)
        return int(getattr(cache, "total_requested_bytes", self.delivered))

    def _take(self, data: bytes) -> None:
        self.delivered += len(data)
        self._sha.update(data)
        self._hashed += len(data)

    def sha256(self) -> str:
        """The digest of the whole file: what the reader did not read is read now."""
        self._call(self._handle.seek, self._hashed)
        while block := self._call(self._handle.read, _BLOCK):
            self._take(block)
        return self._sha.hexdigest()

    def close(self) -> None:
        if not self.closed:
            self._handle.close()
        super().close()

    def _call(self, method: Any, *args: Any) -> Any:
        try:
            return method(*args)
        except Exception as error:  # a storage error mid-read is an unreachable record
            raise unreachable(self.name, error) from None

    def view(self) -> io.BufferedReader:
        """A buffered reader from the start that leaves this file open when closed, for a
        reader that opens a file several times (the CSV header, then the data)."""
        self.seek(0)
        return io.BufferedReader(_Unclosed(self), buffer_size=_GAP)


class _Unclosed(io.RawIOBase):
    """`DigestingFile` seen through a handle whose close leaves it open."""

    def __init__(self, inner: DigestingFile) -> None:
        super().__init__()
        self._inner = inner
        self.name = inner.name

    def readable(self) -> bool:
        return True

    def seekable(self) -> bool:
        return True

    def seek(self, offset: int, whence: int = io.SEEK_SET) -> int:
        return self._inner.seek(offset, whence)

    def tell(self) -> int:
        return self._inner.tell()

    def readinto(self, buffer: WriteableBuffer) -> int:
        return self._inner.readinto(buffer)
