"""Does a report page fit a narrow window? A probe script, appended to a copy of the page,
writes into the DOM how wide the page is against the window and which elements stick out
(wide tables may scroll inside their own box, class "wide"; the page itself must not)."""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

PROBE = """<script>
(function () {
  var width = window.innerWidth, out = [];
  document.querySelectorAll("body *").forEach(function (element) {
    if (element.closest(".wide")) { return; }
    var parent = element.parentElement;
    var sticks = function (e) { return e.getBoundingClientRect().right > width + 1; };
    if (sticks(element) && !(parent !== document.body && sticks(parent))) {
      out.push(element.tagName.toLowerCase() + "." + element.className);
    }
  });
  document.body.setAttribute("data-probe",
    document.documentElement.scrollWidth + " " + width + " " + out.join(","));
})();
</script>"""


def overflow(html: Path, folder: Path, dump_dom: Callable[[str], str]) -> tuple[int, int, str]:
    """(page width, window width, elements sticking out) of `html` in the browser whose
    `--dump-dom` output `dump_dom(uri)` returns."""
    probed = folder / f"probed-{html.name}"
    probed.write_text(
        html.read_text(encoding="utf-8").replace("</body>", PROBE + "</body>"), encoding="utf-8"
    )
    found = re.search(r'data-probe="(\d+) (\d+) ?([^"]*)"', dump_dom(probed.as_uri()))
    assert found is not None, "the probe script did not run"
    return int(found.group(1)), int(found.group(2)), found.group(3)
