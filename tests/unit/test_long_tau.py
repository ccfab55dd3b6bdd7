"""The noise fit extended by Theo1: when it runs, what it decides, and what it leaves alone."""

from __future__ import annotations

import numpy as np
import pytest

from ecssgyro.analysis.allan import allan_deviation
from ecssgyro.analysis.long_tau import coarse_angle, extend_fit, theo1_points
from ecssgyro.analysis.noise_analysis import analyse_noise
from ecssgyro.analysis.noise_fit import TERMS, basis, fit_noise_model
from ecssgyro.analysis.noise_synthesis import synthetic_rate
from ecssgyro.analysis.total_deviation import rate_angle, theo1_deviation
from ecssgyro.data.record import OutputKind, Record

DT = 0.05


def test_theo1_shows_a_rate_random_walk_the_allan_curve_cannot() -> None:
    """2**16 samples (55 min) of ARW and RRW: the Allan fit to T/9 leaves K a bound, the fit
    extended by Theo1 to about 0.35 T shows it, its interval holding the truth."""
    rrw = 2e-5
    rate = synthetic_rate(2**16, DT, arw=1e-3, rrw=rrw, rng=np.random.default_rng(3))
    result = analyse_noise(Record(rate, OutputKind.RATE, DT))
    assert not result.model.coefficients["K"].observable
    assert result.long_tau is not None
    k, estimator, model = result.decided("K")
    assert estimator == "oadev+theo1" and model is result.long_tau.model
    assert k.observable and k.low <= rrw <= k.high
    assert result.long_tau.theo1.tau[0] > result.adev.tau[-1]
    assert model.tau_max == pytest.approx(result.long_tau.theo1.tau[-1])
    assert model.tau_max > 3 * result.adev.tau[-1]
    # the Allan fit still decides the terms it shows
    for name in ("Q", "N", "B"):
        assert result.decided(name) == (result.model.coefficients[name], "oadev", result.model)


def test_no_extension_where_the_allan_curve_shows_k_and_r() -> None:
    rate = synthetic_rate(
        2**16, DT, arw=1e-3, rrw=2e-4, rate_ramp=2e-5, rng=np.random.default_rng(1)
    )
    result = analyse_noise(Record(rate, OutputKind.RATE, DT))
    assert result.model.coefficients["K"].observable
    assert result.model.coefficients["R"].observable
    assert result.long_tau is None
    assert result.decided("K")[1] == "oadev"


def test_an_observed_k_stays_the_allan_fits_when_r_needs_the_extension() -> None:
    rate = synthetic_rate(2**16, DT, arw=1e-3, rrw=2e-5, rng=np.random.default_rng(1))
    result = analyse_noise(Record(rate, OutputKind.RATE, DT))
    assert result.model.coefficients["K"].observable
    assert result.long_tau is not None  # R is not observable
    assert result.decided("K") == (result.model.coefficients["K"], "oadev", result.model)
    assert result.decided("R")[1] == "oadev+theo1"


def test_a_fixed_fit_range_is_not_extended() -> None:
    rate = synthetic_rate(2**14, DT, arw=1e-3, rng=np.random.default_rng(4))
    result = analyse_noise(Record(rate, OutputKind.RATE, DT), fit_range=(None, 50.0))
    assert result.long_tau is None


def test_theo1_points_carry_the_expected_value_of_each_term() -> None:
    rate = synthetic_rate(20_000, DT, arw=1e-3, rng=np.random.default_rng(5))
    theo1 = theo1_deviation(rate_angle(rate, DT), DT, [10, 100, 1000])
    points = theo1_points(theo1)
    avar = basis(np.asarray(theo1.factor * DT, dtype=np.float64))
    # white rate noise: Theo1 at 0.75 m dt is the Allan variance there, 4/3 of it at m dt
    np.testing.assert_allclose(points.design[:, TERMS.index("N")], avar[:, 1] * 4 / 3)
    # a flat flicker floor reads lower in Theo1 (its known bias, about 1.8 at large m)
    assert np.all(points.design[:, TERMS.index("B")] < avar[:, 2])
    assert np.all(points.term_edf > 0)
    np.testing.assert_allclose(points.correlation_tau, 0.75 * theo1.tau)


def test_extension_needs_a_usable_theo1_point_past_the_curve() -> None:
    rate = synthetic_rate(300, 1.0, arw=1e-3, rng=np.random.default_rng(6))
    adev = allan_deviation(rate, 1.0, max_tau=150.0)
    model = fit_noise_model(adev)
    coarse, decimation = coarse_angle(rate_angle(rate, 1.0))
    assert decimation == 1
    # the curve reaches T/2: Theo1's usable points (EDF >= 1) stop short of it
    assert extend_fit(coarse, decimation, 1.0, adev, model, 0.683) is None
