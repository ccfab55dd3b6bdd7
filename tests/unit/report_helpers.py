"""Helpers of the report tests: edited copies of the example specs, a tiny PNG, pdftotext."""

from __future__ import annotations

import shutil
import struct
import subprocess
import zlib
from pathlib import Path
from typing import Any

import yaml

from tests.conftest import SPECS


def edited_spec(tmp_path: Path, edit: Any, name: str = "fog-geo-3axis.yaml") -> Path:
    """A copy of an example spec with `edit(data)` applied to its YAML data."""
    data = yaml.safe_load((SPECS / name).read_text(encoding="utf-8"))
    edit(data)
    target = tmp_path / name
    target.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True), encoding="utf-8")
    return target


def tiny_png(width: int = 4, height: int = 3) -> bytes:
    """A valid RGB PNG of one grey colour, written by hand (no imaging library needed)."""

    def chunk(kind: bytes, body: bytes) -> bytes:
        return (
            struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
        )

    rows = b"".join(b"\x00" + b"\x80\x80\x80" * width for _ in range(height))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(rows))
        + chunk(b"IEND", b"")
    )


def pdf_text(pdf: Path, layout: bool = True) -> str | None:
    """The text of a PDF through pdftotext, or None when poppler-utils is not installed.

    With `layout` the page's columns are kept side by side; without, each table cell's text
    comes out in one piece.
    """
    if shutil.which("pdftotext") is None:
        return None
    options = ["-layout"] if layout else []
    done = subprocess.run(
        ["pdftotext", *options, str(pdf), "-"], capture_output=True, check=True, timeout=60
    )
    return done.stdout.decode("utf-8")
