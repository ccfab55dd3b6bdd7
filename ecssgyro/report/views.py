"""View objects: what a report shows, as frozen dataclasses of ready-to-print text.

A view is built once from the spec (and, for the compliance matrix, the results); the HTML
and PDF renderers only lay it out. Everything a template prints is already a string here, so
the renderers never compute, convert units or choose between sources.
"""

from __future__ import annotations

import base64
import dataclasses
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ecssgyro.core.errors import Location, SpecError, excerpt
from ecssgyro.core.files import confined
from ecssgyro.core.version import __version__
from ecssgyro.spec.model import Document

#: Image files a report can carry, by suffix.
IMAGE_TYPES = {
    ".png": "image/png",
    ".jpg": "image/jpeg",
    ".jpeg": "image/jpeg",
    ".svg": "image/svg+xml",
}
MAX_IMAGE_BYTES = 10_000_000


@dataclass(frozen=True)
class Header:
    """What every page carries: the document id and issue, and who made the report."""

    document_id: str
    issue: str
    title: str
    customer: str
    date: str
    report_title: str
    generator: str

    @classmethod
    def of(cls, document: Document, report_title: str) -> Header:
        return cls(
            document_id=document.id,
            issue=document.issue,
            title=document.title or "",
            customer=document.customer or "",
            date=document.date or "",
            report_title=report_title,
            generator=f"ecssgyro {__version__}",
        )


@dataclass(frozen=True)
class Image:
    """An image embedded in a report: inline in HTML, a file beside the Typst source in PDF."""

    name: str
    media_type: str
    data: bytes = dataclasses.field(repr=False)

    @property
    def data_uri(self) -> str:
        return f"data:{self.media_type};base64,{base64.b64encode(self.data).decode('ascii')}"

    @classmethod
    def read(cls, folder: Path, written: str, name: str, where: Location) -> Image:
        """Read an image a spec names, `written` relative to the spec's `folder` and inside it,
        whose bytes are of the image type its suffix says; anything else is a SpecError."""
        path = confined(folder, written)
        if path is None:
            raise SpecError(
                f"image {excerpt(written)} is outside the spec's folder",
                where=where,
                hint="copy the image next to the spec and give its path relative to the spec",
            )
        media_type = IMAGE_TYPES.get(path.suffix.lower())
        if media_type is None:
            raise SpecError(
                f"image {excerpt(path.name)} is not PNG, JPEG or SVG",
                where=where,
                hint="convert it to .png, .jpg or .svg",
            )
        if not path.is_file():
            raise SpecError(
                f"image file {excerpt(written)} does not exist",
                where=where,
                hint="give the path relative to the spec file",
            )
        with path.open("rb") as handle:
            data = handle.read(MAX_IMAGE_BYTES + 1)
        if len(data) > MAX_IMAGE_BYTES:
            raise SpecError(
                f"image {excerpt(path.name)} is larger than {MAX_IMAGE_BYTES // 1_000_000} MB",
                where=where,
                hint="scale it down: a data sheet photograph needs about 1000 pixels",
            )
        if not _has_signature(data, media_type):
            raise SpecError(
                f"{excerpt(path.name)} does not hold {media_type} data",
                where=where,
                hint="give an image file whose contents match its suffix",
            )
        return cls(name=f"{name}{path.suffix.lower()}", media_type=media_type, data=data)


_SIGNATURES = {"image/png": (b"\x89PNG\r\n\x1a\n",), "image/jpeg": (b"\xff\xd8\xff",)}
_SVG_START = re.compile(
    rb"^(?:\xef\xbb\xbf)?\s*(?:<\?xml[^>]*>\s*)?(?:<!--.*?-->\s*)*(?:<!DOCTYPE[^>]*>\s*)?<svg[\s>]",
    re.S,
)


def _has_signature(data: bytes, media_type: str) -> bool:
    """The first bytes say the type: PNG and JPEG magic numbers, an <svg> root for SVG."""
    if media_type == "image/svg+xml":
        return _SVG_START.match(data[:4096]) is not None
    return data.startswith(_SIGNATURES[media_type])


@dataclass(frozen=True)
class Entry:
    """One labelled item of a report: a label and one or more lines of text."""

    label: str
    lines: tuple[str, ...]


@dataclass(frozen=True)
class MeasuredValue:
    """A measured value as a report prints it, with the verdict on its requirement."""

    text: str
    verdict: str
    verdict_name: str
    basis: str = ""
    """What the value is: 'simulated, BOL', 'measured, EOL = BOL + allowances'."""
    simulated: bool = False
    per_axis: tuple[str, ...] = ()
    """The value of each axis where the requirement was judged axis by axis: 'Y 0.011 deg/h'."""

    @property
    def line(self) -> str:
        """One line for running text: '0.0021 deg/sqrt(h), simulated, BOL (C)', or the verdict
        in words."""
        if not self.text:
            return self.verdict_name
        basis = f", {self.basis}" if self.basis else ""
        return f"{self.text}{basis} ({self.verdict})"


def plain_data(view: Any) -> Any:
    """A view as JSON-ready data (for the Typst renderer); images become their file names."""
    if isinstance(view, Image):
        return {"name": view.name, "media_type": view.media_type}
    if dataclasses.is_dataclass(view) and not isinstance(view, type):
        return {f.name: plain_data(getattr(view, f.name)) for f in dataclasses.fields(view)}
    if isinstance(view, list | tuple):
        return [plain_data(item) for item in view]
    if isinstance(view, dict):
        return {str(key): plain_data(value) for key, value in view.items()}
    return view


def images_of(view: Any) -> list[Image]:
    """Every image a view holds, wherever in it."""
    if isinstance(view, Image):
        return [view]
    if dataclasses.is_dataclass(view) and not isinstance(view, type):
        return [img for f in dataclasses.fields(view) for img in images_of(getattr(view, f.name))]
    if isinstance(view, list | tuple):
        return [img for item in view for img in images_of(item)]
    return []
