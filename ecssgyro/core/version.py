"""The version of ecssgyro, which results, reports and campaigns record as their maker.

It lives in `core` so that every layer can name it without importing the root package,
whose API imports the layers."""

from __future__ import annotations

__version__ = "0.1.0"
