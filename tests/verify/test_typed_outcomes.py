"""The typed hand-off between record analyses and procedures (`verify.tasks.Values`)."""

from __future__ import annotations

import inspect
import typing

import pytest

from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.verify.analyses import ANALYSES
from ecssgyro.verify.analyses.bias import BiasWindows
from ecssgyro.verify.analyses.scale_factor import RateRuns
from ecssgyro.verify.procedures.base import NotVerifiable, usable
from ecssgyro.verify.tasks import Outcome, RecordTask, Values


def _record() -> CampaignRecord:
    # usable() reads only the file name of a record
    return CampaignRecord.model_construct(file="r.npz", unit="U1")


def _outcome(values: Values | None, problem: str | None = None) -> Outcome:
    return Outcome(RecordTask("bias", "r.npz"), values, problem)


def test_every_analysis_returns_its_own_values_class() -> None:
    classes = set()
    for name, analysis in ANALYSES.items():
        returned = typing.get_type_hints(analysis)["return"]
        assert inspect.isclass(returned) and issubclass(returned, Values), name
        classes.add(returned)
    # two analyses share one result shape: the whole-revolution runs and the low-rate runs
    assert len(classes) == len(ANALYSES) - 1


def test_usable_gives_the_planned_values_typed() -> None:
    windows = BiasWindows([1e-6], [1e-7], [0.0], 100.0, None)
    found = usable(
        [(_record(), _outcome(windows)), (_record(), _outcome(None, "short"))], BiasWindows
    )
    assert [values for _, values in found] == [windows]


def test_usable_refuses_values_of_another_analysis() -> None:
    with pytest.raises(TypeError, match="gave RateRuns, not the BiasWindows planned"):
        usable([(_record(), _outcome(RateRuns([])))], BiasWindows)


def test_no_analysed_record_is_not_verifiable_with_the_problems() -> None:
    with pytest.raises(NotVerifiable, match="no record could be analysed: too short"):
        usable([(_record(), _outcome(None, "too short"))], BiasWindows)
