"""The date a written document carries, the same in every format that records one.

A document is dated by the issue date its spec gives, so that the same inputs give the same
bytes; without one, by SOURCE_DATE_EPOCH (the reproducible-builds convention), else by the
day it is written. Never by a placeholder date that reads like a real one.
"""

from __future__ import annotations

import datetime as dt
import os


def document_date(declared: str | None) -> dt.date:
    """The declared ISO 8601 date (its first ten characters), else SOURCE_DATE_EPOCH, else
    today (UTC). A declared text that is not a date falls through to the next rule."""
    if declared:
        try:
            return dt.date.fromisoformat(declared.strip()[:10])
        except ValueError:
            pass
    epoch = os.environ.get("SOURCE_DATE_EPOCH", "").strip()
    if epoch.isdigit():
        try:
            return dt.datetime.fromtimestamp(int(epoch), tz=dt.UTC).date()
        except (OverflowError, OSError, ValueError):
            pass  # beyond the calendar: the day of writing, as without the variable
    return dt.datetime.now(tz=dt.UTC).date()


def document_moment(declared: str | None) -> dt.datetime:
    """The document date as midnight UTC, for formats that record a time as well."""
    return dt.datetime.combine(document_date(declared), dt.time(), tzinfo=dt.UTC)
