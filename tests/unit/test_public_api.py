"""The package's public API is what __all__ lists, and every name there exists."""

from __future__ import annotations

import ecssgyro


def test_all_names_exist_and_are_sorted() -> None:
    for name in ecssgyro.__all__:
        assert hasattr(ecssgyro, name), name
    assert list(ecssgyro.__all__) == sorted(ecssgyro.__all__)


def test_version_matches_the_package_metadata() -> None:
    from importlib.metadata import version

    assert ecssgyro.__version__ == version("ecssgyro")
