"""A one-line progress report on stderr for long jobs: redrawn on a terminal, else by quarters."""

from __future__ import annotations

from typing import TextIO


class Progress:
    """Called with (done, total): 'Allan deviation: 12/80 taus (15 %)'."""

    def __init__(self, stream: TextIO, task: str, items: str) -> None:
        self.stream, self.task, self.items = stream, task, items
        self.tty = stream.isatty()
        self.shown = -1

    def __call__(self, done: int, total: int) -> None:
        percent = 100 * done // total if total else 100
        line = f"{self.task}: {done}/{total} {self.items} ({percent} %)"
        if self.tty:
            self.stream.write(f"\r{line}")
            if done >= total:
                self.stream.write("\n")
        elif percent // 25 > self.shown:
            self.shown = percent // 25
            self.stream.write(f"{line}\n")
        self.stream.flush()
