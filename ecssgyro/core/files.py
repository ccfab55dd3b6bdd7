"""Writing files so that a reader never sees half of one; reading only inside a folder.

Every file ecssgyro writes goes through `write_atomically`: the bytes go to a temporary file
in the target's folder, are flushed to disk, and the temporary file then takes the target's
name in one step. Killed at any moment, the target holds the old bytes or the new ones, never
a mix. Without `replace` the name is taken by an exclusive link, so two runs writing the same
file at once cannot both succeed. `staged_folder` does the same for a whole folder of files.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

from ecssgyro.core.errors import OutputError


def same_file(a: Path, b: Path) -> bool:
    """True when two paths name one file: the same path, a symbolic or a hard link."""
    try:
        return os.path.samefile(a, b)
    except OSError:
        return False


def confined(folder: Path, name: str) -> Path | None:
    """`name` resolved inside `folder`, or None when it leaves it: an absolute path, a `..`
    that climbs out, or a symbolic link pointing elsewhere. Files a document names are read
    only from the document's own folder, so a document received from outside cannot carry
    other local files out in what the tool writes."""
    relative = Path(name)
    if relative.is_absolute() or relative.drive:
        return None
    path = folder / relative
    try:
        inside = path.resolve().is_relative_to(folder.resolve())
    except (OSError, RuntimeError):  # a symlink loop
        return None
    return path if inside else None


def check_target(path: Path, *, replace: bool) -> None:
    """Refuse a target that cannot be a file: a folder, a path under a file, a missing folder,
    or an existing file when replacing was not asked for."""
    if path.is_dir():
        raise OutputError(f"{path} is a folder", hint="name a file inside it")
    parent = path.parent
    for ancestor in (parent, *parent.parents):
        if ancestor.exists():
            if not ancestor.is_dir():
                raise OutputError(
                    f"{ancestor} is a file, so {path} cannot be created under it",
                    hint="name a file in an existing folder",
                )
            break
    if not parent.is_dir():
        raise OutputError(f"folder {parent} does not exist", hint="create it first")
    if path.exists() and not replace:
        raise OutputError(
            f"{path} exists; not overwriting it", hint="choose another file, or replace it"
        )


def write_atomically(path: Path, data: bytes | str, *, replace: bool = False) -> None:
    """Write `data` to `path` all at once: temporary file, fsync, then one rename or link.

    `replace` False: `path` must not exist, and if another run creates it meanwhile this one
    fails instead of overwriting it."""
    check_target(path, replace=replace)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    temporary = _temporary_beside(path)
    try:
        with temporary.open("wb") as handle:
            handle.write(payload)
            handle.flush()
            os.fsync(handle.fileno())
        _take_name(temporary, path, replace=replace)
    except FileExistsError:
        raise OutputError(
            f"{path} appeared while this run was writing it; not overwriting it",
            hint="another run writes the same file; choose another name",
        ) from None
    except OSError as error:
        raise OutputError(
            f"cannot write {path}: {error.strerror or error}",
            hint="check the free space and the folder's permissions; the previous file, if "
            "any, is unchanged",
        ) from None
    finally:
        temporary.unlink(missing_ok=True)
    _sync_folder(path.parent)


def _temporary_beside(path: Path) -> Path:
    handle, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    os.close(handle)
    return Path(name)


def _take_name(temporary: Path, path: Path, *, replace: bool) -> None:
    if replace:
        os.replace(temporary, path)
        return
    try:
        os.link(temporary, path)  # fails with FileExistsError if the name is taken
    except FileExistsError:
        raise
    except OSError:  # a file system without hard links: check, then rename
        if path.exists():
            raise FileExistsError(path) from None
        os.replace(temporary, path)


def _sync_folder(folder: Path) -> None:
    """Make a rename durable: fsync the folder where the file system allows it."""
    with contextlib.suppress(OSError):
        descriptor = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(descriptor)
        finally:
            os.close(descriptor)


@contextlib.contextmanager
def staged_folder(final: Path, *, marker: str) -> Iterator[Path]:
    """A new hidden folder beside `final` to fill; on success its files take their place.

    `final` absent or empty: the staged folder is renamed to it in one step. `final` holding
    files (replacing on purpose): `marker`, the file that makes the set valid (campaign.yaml),
    is deleted first, the other files are moved in one by one and `marker` last, so an
    interruption leaves no marker beside a mix of old and new files. On failure the staged
    folder is removed and `final` is as it was."""
    if final.exists() and not final.is_dir():
        raise OutputError(f"{final} exists and is not a folder", hint="choose another folder")
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
        staged = Path(tempfile.mkdtemp(prefix=f".{final.name}.", suffix=".part", dir=final.parent))
    except OSError as error:
        raise OutputError(
            f"cannot create a folder beside {final}: {error.strerror or error}",
            hint="check the path and the permissions",
        ) from None
    try:
        yield staged
        if final.is_dir() and any(final.iterdir()):
            _move_into(staged, final, marker)
        else:
            if final.is_dir():
                final.rmdir()
            os.replace(staged, final)
    except BaseException:
        shutil.rmtree(staged, ignore_errors=True)
        raise
    _sync_folder(final.parent)


def _move_into(staged: Path, final: Path, marker: str) -> None:
    (final / marker).unlink(missing_ok=True)
    _sync_folder(final)
    for source in sorted(p for p in staged.rglob("*") if p.is_file()):
        relative = source.relative_to(staged)
        if relative == Path(marker):
            continue
        target = final / relative
        target.parent.mkdir(parents=True, exist_ok=True)
        os.replace(source, target)
    if (staged / marker).exists():
        os.replace(staged / marker, final / marker)
    shutil.rmtree(staged, ignore_errors=True)
    _sync_folder(final)
