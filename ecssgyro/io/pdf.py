"""PDF renderer through Typst: A4, page numbers, document id and issue in every header.

The report data never become Typst source. The view goes to the template as one JSON string
in ``sys.inputs`` and the template reads it with ``json(bytes(...))``, so a spec string holding
``#read("/etc/passwd")`` is printed as those characters, not run. The compilation root is a
fresh folder holding only the templates and the view's images, and only the fonts embedded in
Typst are used, so the same view gives the same PDF on any machine.
"""

from __future__ import annotations

import datetime as dt
import json
import shutil
import tempfile
import warnings
from pathlib import Path
from typing import Any

import typst

from ecssgyro.core.dates import document_moment
from ecssgyro.core.errors import SpecError
from ecssgyro.core.resources import resource_dir
from ecssgyro.report.views import Header, images_of, plain_data


def view_json(view: Any) -> str:
    """The view as the JSON text the Typst template reads."""
    return json.dumps(plain_data(view), ensure_ascii=False, sort_keys=True)


def _timestamp(header: Header | None) -> dt.datetime:
    """The document date as the PDF creation date, so that reports are reproducible."""
    return document_moment(header.date if header is not None else None)


def render_pdf(template: str, view: Any) -> bytes:
    """Compile the Typst template `template` (e.g. 'datasheet.typ') for `view` into PDF bytes."""
    with tempfile.TemporaryDirectory(prefix="ecssgyro-typst-") as folder:
        root = Path(folder)
        for source in resource_dir("templates").glob("*.typ"):
            shutil.copyfile(source, root / source.name)
        for image in images_of(view):
            (root / image.name).write_bytes(image.data)
        try:
            pdf, warnings_of_typst = typst.compile_with_warnings(
                root / template,
                root=root,
                format="pdf",
                font_paths=[],
                ignore_system_fonts=True,
                sys_inputs={"data": view_json(view)},
                timestamp=_timestamp(getattr(view, "header", None)),
            )
        except typst.TypstError as error:
            raise SpecError(
                f"the PDF could not be typeset: {error.message}",
                hint="check the images the spec points to",
            ) from error
    for warning in warnings_of_typst:
        # a missing glyph or an unknown font would silently change the PDF; say so
        warnings.warn(f"typst: {warning.message}", TypstWarning, stacklevel=2)
    assert isinstance(pdf, bytes)
    return pdf


class TypstWarning(UserWarning):
    """A warning Typst gave while typesetting a report (tests turn it into an error)."""
