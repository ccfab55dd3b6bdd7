"""The Jinja environment of the reports: strict about missing fields, escaping by default."""

from __future__ import annotations

import jinja2
import pytest

from ecssgyro.core.resources import resource_dir
from ecssgyro.io.templating import environment


def test_a_misspelt_field_is_an_error_not_an_empty_cell() -> None:
    template = environment().from_string("{{ view.nmae }}")
    with pytest.raises(jinja2.UndefinedError):
        template.render(view={"name": "x"})


def test_values_are_escaped_by_default() -> None:
    rendered = environment().from_string("<td>{{ text }}</td>").render(text="<i>&\"'</i>")
    assert rendered == "<td>&lt;i&gt;&amp;&#34;&#39;&lt;/i&gt;</td>"


def test_templates_come_from_the_templates_folder() -> None:
    folder = resource_dir("templates")
    for name in ("base.html.j2", "datasheet.html.j2", "report.css", "report.typ", "datasheet.typ"):
        assert (folder / name).is_file()
    assert environment().get_template("datasheet.html.j2").filename == str(
        folder / "datasheet.html.j2"
    )
