"""The Jinja environment of the HTML reports: templates from `templates/`, autoescaped, strict.

Autoescape makes every value a template prints plain text (a spec string holding
``<script>`` shows as those characters); StrictUndefined makes a misspelt field an error
instead of an empty cell.
"""

from __future__ import annotations

from functools import lru_cache

import jinja2

from ecssgyro.core.resources import resource_dir


@lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    """The one environment; templates are found in an editable install and in a wheel alike."""
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(resource_dir("templates")),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
