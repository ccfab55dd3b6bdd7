"""The SHA-256 of a file: the identity of every spec, campaign and record a verdict rests on."""

from __future__ import annotations

import hashlib
from functools import lru_cache
from pathlib import Path


def record_sha256(name: str) -> str:
    """The SHA-256 of a record named by a local path or an fsspec URL (read in blocks)."""
    from ecssgyro.data.remote import is_url, open_url

    if not is_url(name):
        return sha256_of(Path(name))
    with open_url(name) as remote:
        return remote.sha256()


def sha256_of(path: Path) -> str:
    """The file's SHA-256. A record serves several analyses in one run, each checking it
    against its campaign entry; the file is hashed once while its size and time stamp
    stay the same."""
    status = path.stat()
    return _sha256(str(path.resolve()), status.st_size, status.st_mtime_ns)


@lru_cache(maxsize=4096)
def _sha256(path: str, size: int, mtime_ns: int) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()
