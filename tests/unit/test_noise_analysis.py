"""The record-level pipeline gives the same curve whatever the output kind."""

from __future__ import annotations

import numpy as np
import pytest

from ecssgyro.analysis.noise_analysis import analyse_noise
from ecssgyro.analysis.noise_synthesis import synthetic_rate
from ecssgyro.data.record import OutputKind, Record, unwrap_counter
from ecssgyro.errors import RecordError

DT = 0.01


def test_rate_increment_and_wrapped_counter_agree() -> None:
    rate = synthetic_rate(20_000, DT, arw=1e-4, bias=7e-5, rng=np.random.default_rng(9))
    as_rate = analyse_noise(Record(rate, OutputKind.RATE, DT), grid="octave")
    as_increment = analyse_noise(Record(rate * DT, OutputKind.INCREMENT, DT), grid="octave")
    angle = np.concatenate([[0.0], np.cumsum(rate * DT)])
    counter = np.mod(angle, 1e-3)  # wraps about every 14 s
    as_counter = analyse_noise(
        Record(unwrap_counter(counter, 1e-3), OutputKind.CUMULATED_INCREMENT, DT), grid="octave"
    )
    np.testing.assert_allclose(as_increment.adev.deviation, as_rate.adev.deviation, rtol=1e-9)
    np.testing.assert_allclose(as_counter.adev.deviation, as_rate.adev.deviation, rtol=1e-6)
    assert as_rate.model.coefficients["N"].observable


def test_lag1_identification_band() -> None:
    rate = synthetic_rate(20_000, DT, arw=1e-4, rng=np.random.default_rng(10))
    result = analyse_noise(Record(rate, OutputKind.RATE, DT), noise_identification="lag1")
    assert result.noise_identification == "lag1"
    assert np.all(result.band.alpha[:10] == 0)


def test_invalid_sample_refused() -> None:
    valid = np.ones(100, dtype=bool)
    valid[40] = False
    with pytest.raises(RecordError, match="sample 40"):
        analyse_noise(Record(np.zeros(100), OutputKind.RATE, 1.0, valid=valid))
