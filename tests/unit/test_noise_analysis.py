"""The record-level pipeline gives the same curve whatever the output kind."""

from __future__ import annotations

import numpy as np
import pytest

from ecssgyro.analysis.noise_analysis import analyse_noise, longest_valid_run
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


def test_longest_valid_run() -> None:
    rate = synthetic_rate(1000, 1.0, arw=1e-4, rng=np.random.default_rng(12))
    valid = np.ones(1000, dtype=bool)
    valid[[10, 400, 401]] = False
    assert longest_valid_run(valid) == (402, 1000)
    result = analyse_noise(Record(rate, OutputKind.RATE, 1.0, valid=valid))
    assert (result.first_sample, result.samples, result.left_out) == (402, 598, 402)
    expected = analyse_noise(Record(rate[402:], OutputKind.RATE, 1.0))
    np.testing.assert_allclose(result.adev.deviation, expected.adev.deviation)
    with pytest.raises(RecordError, match="no run of valid samples"):
        analyse_noise(Record(rate, OutputKind.RATE, 1.0, valid=np.zeros(1000, dtype=bool)))


def test_rate_records_are_fitted_from_ten_samples() -> None:
    rate = synthetic_rate(20_000, DT, arw=1e-4, rng=np.random.default_rng(13))
    as_rate = analyse_noise(Record(rate, OutputKind.RATE, DT))
    as_increment = analyse_noise(Record(rate * DT, OutputKind.INCREMENT, DT))
    assert as_rate.model.tau_min == pytest.approx(10 * DT)
    assert as_increment.model.tau_min == pytest.approx(DT)
