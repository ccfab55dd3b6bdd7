"""An HDF5 record is read once in a child process, with a time limit, before this process
touches it.

Damaged bytes inside an HDF5 file's structure (object headers, B-trees, heaps) can make the
HDF5 library loop for ever or crash the process (found by flipping 8 random bytes of
chunked, compressed records with attributes: 4 draws in 2000, 3 loops and a segmentation
fault), and no Python code can interrupt a call into the library. So the child walks the file
exactly as the reader does (every object, every dataset's unit attribute, then every dataset's
values) and this process opens the file only when the child finished cleanly; a loop, a crash
or an error there is one `RecordError` line here. The child is a plain interpreter running
only h5py, so it works inside process pools and distributed workers too.

A file is checked once per size and time stamp per process (an analysis per record in one
run would otherwise check it again each time).
"""

from __future__ import annotations

import subprocess
import sys
from functools import lru_cache
from pathlib import Path

from ecssgyro.core.errors import Location, RecordError, excerpt

#: Time the child may take: this much, plus a second for every MB_PER_SECOND megabytes.
BASE_SECONDS = 30.0
MB_PER_SECOND = 20.0
#: The child's exit code for an error h5py raised (its message is the child's last line).
_FAILED = 3

#: What the child runs: the reader's walk over the file, and nothing of ecssgyro (-P keeps
#: the working folder off its import path).
_WALK = f"""
import sys
import h5py
path = sys.argv[1]
try:
    with h5py.File(path, "r") as handle:
        datasets = []
        def visit(name, item):
            if isinstance(item, h5py.Dataset):
                item.attrs.get("unit", item.attrs.get("units"))
                datasets.append(name)
        handle.visititems(visit)
        for name in datasets:
            handle[name][()]
except Exception as error:
    print((str(error).split(". ")[0] or type(error).__name__).replace("\\n", " "))
    sys.exit({_FAILED})
"""


def time_limit(size: int) -> float:
    """Seconds a clean read of a file of `size` bytes may take in the child."""
    return BASE_SECONDS + size / (MB_PER_SECOND * 1e6)


#: The HDF5 superblock's signature, at offset 0 or a power of two from 512 (a user block).
SIGNATURE = b"\x89HDF\r\n\x1a\n"


def has_signature(path: Path) -> bool:
    """Whether the file carries the HDF5 signature where the format puts it."""
    size = path.stat().st_size
    with path.open("rb") as handle:
        offset = 0
        while offset + len(SIGNATURE) <= size:
            handle.seek(offset)
            if handle.read(len(SIGNATURE)) == SIGNATURE:
                return True
            offset = max(512, offset * 2)
    return False


def check_hdf5_structure(path: Path) -> None:
    """Raise a RecordError when reading `path` with h5py fails, loops or crashes. A file
    without the signature is refused here: the library would not read past its search."""
    if not has_signature(path):
        raise _refusal(str(path), "no HDF5 signature (not an HDF5 file, or its start is lost)")
    status = path.stat()
    _checked(str(path.resolve()), status.st_size, status.st_mtime_ns)


def _refusal(path: str, reason: str) -> RecordError:
    return RecordError(
        f"cannot read the HDF5 file: {reason}",
        where=Location(path),
        hint="the file is damaged, truncated or not of its format; write it again",
    )


@lru_cache(maxsize=4096)
def _checked(path: str, size: int, mtime_ns: int) -> None:
    limit = time_limit(size)
    try:
        done = subprocess.run(
            [sys.executable, "-P", "-c", _WALK, path],
            capture_output=True,
            text=True,
            timeout=limit,
            stdin=subprocess.DEVNULL,
        )
    except subprocess.TimeoutExpired:
        raise _refusal(
            path, f"the HDF5 library did not finish reading it in {limit:.0f} s"
        ) from None
    if done.returncode == 0:
        return
    if done.returncode == _FAILED:
        lines = done.stdout.strip().splitlines() or ["unknown error"]
        raise _refusal(path, excerpt(lines[-1], 80))
    if done.returncode < 0:
        raise _refusal(path, f"the HDF5 library crashed reading it (signal {-done.returncode})")
    last = excerpt((done.stderr.strip().splitlines() or ["no message"])[-1], 80)
    raise _refusal(path, f"the reader stopped with exit code {done.returncode}: {last}")
