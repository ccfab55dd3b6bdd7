"""Progress of a long job on stderr, with the time it has taken and the time it still needs.

On a terminal, a rich progress bar redrawn in place (count, percent, elapsed, ETA), with
notes (a record's problem) printed above it; elsewhere (a log, CI) plain lines, by quarters
or one per step, each with the same estimate, so that nothing redraws in a file. The estimate
is the pace so far: elapsed time per step done, times the steps left.
"""

from __future__ import annotations

import atexit
import os
import time
from collections.abc import Callable
from types import TracebackType
from typing import Any, TextIO

#: Width of the bar, and of everything on its line but what is being done (for 999/999 steps).
BAR_WIDTH = 20
FIXED_WIDTH = 80


def duration_text(seconds: float) -> str:
    """'45 s', '3 min 20 s', '2 h 05 min': as precise as a wait needs."""
    whole = round(seconds)
    if whole < 60:
        return f"{whole} s"
    minutes, secs = divmod(whole, 60)
    if minutes < 60:
        return f"{minutes} min {secs:02d} s"
    hours, minutes = divmod(minutes, 60)
    return f"{hours} h {minutes:02d} min"


def remaining(elapsed: float, done: int, total: int) -> float | None:
    """Seconds still needed at the pace so far; None before the first step is done."""
    if done <= 0 or total <= 0:
        return None
    return elapsed / done * max(0, total - done)


class Progress:
    """Called with (done, total[, what]): 'simulate: 12/80 output samples (15 %), 5 s
    elapsed, about 28 s left'. The bar closes at the last step, at the end of a `with`
    block, or when the process exits, whichever comes first."""

    def __init__(
        self,
        stream: TextIO,
        task: str,
        items: str,
        *,
        every_step: bool = False,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.stream, self.task, self.items = stream, task, items
        self.every_step = every_step
        self.clock = clock
        self.start = clock()
        self.tty = stream.isatty()
        self.shown = -1
        self._bar: Any = None  # the rich Progress while it is drawn
        self._bar_task: Any = None

    def __enter__(self) -> Progress:
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        self.close()

    def close(self) -> None:
        """Leave the bar as it stands and give the terminal its cursor back."""
        if self._bar is not None:
            self._bar.stop()
            self._bar = None
            atexit.unregister(self.close)

    def note(self, text: str) -> None:
        """A line for the reader (a problem found on the way), above the bar on a terminal."""
        if self._bar is not None:
            self._bar.console.print(text, markup=False, highlight=False)
        else:
            self.stream.write(f"{text}\n")
            self.stream.flush()

    def __call__(self, done: int, total: int, what: str = "") -> None:
        if self.tty:
            self._draw(done, total, what)
        else:
            self._write(done, total, what)
        if done >= total:
            self.close()

    def line(self, done: int, total: int, what: str = "") -> str:
        """The plain line of one step: count, percent, elapsed time and the estimate."""
        percent = 100 * done // total if total else 100
        elapsed = self.clock() - self.start
        text = f"{self.task}: {done}/{total} {self.items} ({percent} %)"
        if what:
            text += f" {what}"
        text += f", {duration_text(elapsed)} elapsed"
        left = remaining(elapsed, done, total)
        if left is not None and done < total:
            text += f", about {duration_text(left)} left"
        return text

    def _write(self, done: int, total: int, what: str) -> None:
        percent = 100 * done // total if total else 100
        if self.every_step or percent // 25 > self.shown:
            self.shown = percent // 25
            self.stream.write(f"{self.line(done, total, what)}\n")
            self.stream.flush()

    def _draw(self, done: int, total: int, what: str) -> None:
        elapsed = self.clock() - self.start
        left = remaining(elapsed, done, total)
        fields = {
            "elapsed": duration_text(elapsed),
            "left": "-" if left is None else duration_text(left),
            # what is being done gives way when the terminal is narrow; the counts never do
            "what": what[: max(0, self._width() - FIXED_WIDTH)],
        }
        if self._bar is None:
            self._bar, self._bar_task = self._new_bar(done, total, fields)
        else:
            self._bar.update(self._bar_task, completed=done, total=total, refresh=True, **fields)

    def _width(self) -> int:
        """Columns of the terminal the stream writes to (80 when it cannot tell)."""
        try:
            return os.get_terminal_size(self.stream.fileno()).columns
        except (OSError, ValueError):
            return 80

    def _new_bar(self, done: int, total: int, fields: dict[str, str]) -> tuple[Any, Any]:
        """A rich bar on this stream, imported only when a terminal shows one; redrawn on each
        step (no refresh thread), stdout and stderr left as they are, and the times those of
        the plain lines (the pace since the job started)."""
        from rich.console import Console
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            TaskProgressColumn,
            TextColumn,
        )
        from rich.progress import Progress as Bar

        bar = Bar(
            TextColumn(f"{self.task}:"),
            BarColumn(bar_width=BAR_WIDTH),
            MofNCompleteColumn(),
            TextColumn(self.items),
            TaskProgressColumn(),
            TextColumn("{task.fields[elapsed]}, ETA {task.fields[left]}"),
            TextColumn("{task.fields[what]}"),
            console=Console(file=self.stream),
            auto_refresh=False,
            redirect_stdout=False,
            redirect_stderr=False,
            get_time=self.clock,
        )
        task = bar.add_task(
            self.task,
            total=total,
            completed=done,
            what=fields["what"],
            elapsed=fields["elapsed"],
            left=fields["left"],
        )
        bar.start()
        bar.refresh()
        atexit.register(self.close)  # a job that fails half-way still gives the cursor back
        return bar, task
