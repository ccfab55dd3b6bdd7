"""Bias over T against 5.4.2.3.2b note 1: the noise part of the estimate (about the white
noise's standard error sigma / sqrt(n)) against the requirement's limit as the criterion."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from tests.verify.handmade import DEG_PER_H, HandRecord, white, write_campaign
from tests.verify.simulated import run

DT = 0.1
T = 100.0
SIGMA = 1.0  # deg/h per sample
BIAS = 0.02  # deg/h, exactly, in every window
STANDARD_ERROR = SIGMA / math.sqrt(T / DT)  # 0.0316 deg/h
SPEC = """\
requirements:
  - {id: LOOSE, metric: bias.compensated, limit: 1 deg/h, observation_time: 100 s}
  - {id: MIDDLE, metric: bias.compensated, limit: 0.2 deg/h, observation_time: 100 s}
  - {id: TIGHT, metric: bias.compensated, limit: 0.08 deg/h, observation_time: 100 s}
"""


def test_the_noise_part_is_judged_against_the_criterion(tmp_path: Path) -> None:
    time = np.arange(0.0, 3 * T, DT)
    noise = white(len(time), SIGMA, seed=2).reshape(3, -1)
    noise -= noise.mean(axis=1, keepdims=True)  # each window's mean bias is exactly BIAS
    rate = (BIAS + noise.ravel()) * DEG_PER_H
    record = HandRecord("static", "static", time, rate)
    results = run(tmp_path, SPEC, write_campaign(tmp_path, [record]))
    tight = results.requirement("TIGHT")
    assert tight.measured is not None and tight.measured.uncertainty_si is not None
    assert tight.measured.si == pytest.approx(BIAS * DEG_PER_H, rel=1e-6)
    # the estimator errs on the safe side of the standard error, by 40 % at most
    ratio = tight.measured.uncertainty_si / (STANDARD_ERROR * DEG_PER_H)
    assert 1.0 <= ratio <= 1.4
    # 0.032-0.044 deg/h of noise: over a third of 0.08, so the 0.02 deg/h does not settle it
    assert tight.verdict == "partially-compliant"
    assert "noise part of the estimates not under a third" in tight.justification
    # 0.16-0.22 of 0.2 deg/h; 0.03-0.04 of 1 deg/h
    middle = results.requirement("MIDDLE")
    assert "under a third but not a tenth" in middle.justification
    assert middle.verdict == "compliant"
    assert "under a tenth" in results.requirement("LOOSE").justification
