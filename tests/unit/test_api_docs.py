"""docs/api.md's examples run as written, from the project folder."""

from __future__ import annotations

import doctest

import pytest

from tests.conftest import ROOT


def test_the_api_page_runs(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    failures, tried = doctest.testfile(
        str(ROOT / "docs" / "api.md"),
        module_relative=False,
        optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE,
        report=True,
    )
    assert tried > 15 and failures == 0


def test_a_record_kind_may_be_given_as_text_and_a_wrong_one_is_one_line() -> None:
    import numpy as np

    from ecssgyro import Record
    from ecssgyro.core.errors import RecordError
    from ecssgyro.data.record import OutputKind

    assert Record(output=np.zeros(4), kind="rate", sample_interval=1.0).kind is OutputKind.RATE  # type: ignore[arg-type]
    with pytest.raises(RecordError, match="unknown output kind 'speed'"):
        Record(output=np.zeros(4), kind="speed", sample_interval=1.0)  # type: ignore[arg-type]
