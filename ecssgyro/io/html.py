"""HTML renderer: one self-contained file (inline CSS and images), printable, semantic tables."""

from __future__ import annotations

from typing import Any

from ecssgyro.io.templating import environment


def render_html(template: str, view: Any) -> str:
    """Render `view` with the Jinja template `template` (e.g. 'datasheet.html.j2')."""
    return environment().get_template(template).render(view=view)
