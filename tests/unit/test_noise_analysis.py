"""The record-level pipeline gives the same curve whatever the output kind."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from ecssgyro.analysis.noise_analysis import RATE_FIT_START, analyse_noise, longest_valid_run
from ecssgyro.analysis.noise_synthesis import synthetic_rate
from ecssgyro.core.errors import RecordError
from ecssgyro.data.record import OutputKind, Record, unwrap_counter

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


def test_fit_starts_where_the_output_filter_stops_acting() -> None:
    arw = 1e-4
    rate = synthetic_rate(100_000, DT, arw=arw, rng=np.random.default_rng(13))
    plain = analyse_noise(Record(rate, OutputKind.RATE, DT))
    assert plain.model.tau_min == pytest.approx(DT)  # steep from the first tau
    b, a = signal.butter(2, 0.1)  # a filter at a tenth of Nyquist flattens the first taus
    filtered = analyse_noise(Record(signal.lfilter(b, a, rate), OutputKind.RATE, DT))
    assert filtered.model.tau_min > 5 * DT
    n = filtered.model.coefficients["N"]
    assert n.observable and n.low <= arw <= n.high


def test_rate_record_without_a_steep_start_is_fitted_from_ten_samples() -> None:
    flicker = synthetic_rate(50_000, DT, bias_instability=1e-5, rng=np.random.default_rng(14))
    result = analyse_noise(Record(flicker, OutputKind.RATE, DT))
    assert result.model.tau_min == pytest.approx(RATE_FIT_START * DT)
