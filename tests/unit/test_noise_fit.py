"""Noise fit on exact and simulated curves; bounds, templates, integrated noise, AWN."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.allan import AllanDeviation, Variant, allan_deviation, confidence_band
from ecssgyro.analysis.noise_fit import (
    TERMS,
    Verdict,
    basis,
    check_adev_template,
    check_psd_template,
    fit_noise_model,
    integrated_angle_noise,
    loglog_interpolate,
    slope_method,
)
from ecssgyro.analysis.noise_synthesis import synthetic_rate
from ecssgyro.analysis.psd import rate_psd
from ecssgyro.core.errors import AnalysisError

TRUE = {"Q": 2e-6, "N": 1e-5, "B": 3e-6, "K": 2e-7, "R": 1e-8}


def exact_curve(values: dict[str, float], n: int = 10_000_000, dt: float = 0.01) -> AllanDeviation:
    """A noise-free Allan deviation curve of the IEEE 952 model, on a dense grid to T/9."""
    factors = np.unique(np.round(10 ** (np.arange(0, 60) / 10))).astype(np.int64)
    factors = factors[factors <= n // 9]
    tau = factors * dt
    squared = np.array([values.get(t, 0.0) ** 2 for t in TERMS])
    deviation = np.sqrt(basis(tau) @ squared)
    return AllanDeviation(
        Variant.OVERLAPPING, tau, factors, deviation, n + 1 - 2 * factors, dt, n + 1
    )


def test_exact_curve_is_recovered() -> None:
    model = fit_noise_model(exact_curve(TRUE))
    for name, value in TRUE.items():
        c = model.coefficients[name]
        assert c.observable, name
        assert c.value == pytest.approx(value, rel=1e-6), name
        assert c.low < value < c.high


def test_missing_terms_are_bounds_never_nan_or_negative() -> None:
    rate = synthetic_rate(2**15, 0.1, arw=1e-4, rng=np.random.default_rng(1))
    model = fit_noise_model(allan_deviation(rate, 0.1))
    assert model.coefficients["N"].observable
    for name in ("B", "K", "R"):
        c = model.coefficients[name]
        assert not c.observable
        assert math.isfinite(c.value) and c.value >= 0 and c.low == 0.0 and c.high == c.value
    assert np.all(model.squared >= 0)


def test_restricted_terms_report_a_bound_from_the_curve() -> None:
    curve = exact_curve({"N": 1e-5})
    model = fit_noise_model(curve, terms=("N",))
    k = model.coefficients["K"]
    assert not k.observable and k.value > 0 and math.isfinite(k.value)


def test_fit_range_checks() -> None:
    with pytest.raises(AnalysisError, match="Allan points"):
        fit_noise_model(exact_curve(TRUE), tau_min=1.0, tau_max=1.2)


def test_slope_method_reads_each_term_where_it_dominates() -> None:
    readings = slope_method(exact_curve({"N": 1e-5}))
    assert readings["N"] == pytest.approx(1e-5, rel=1e-9)
    readings = slope_method(exact_curve({"B": 3e-6}))
    assert readings["B"] == pytest.approx(3e-6, rel=1e-9)
    readings = slope_method(exact_curve({"Q": 2e-6, "K": 2e-7}))
    assert readings["Q"] == pytest.approx(2e-6, rel=0.05)
    assert readings["K"] == pytest.approx(2e-7, rel=0.05)


def test_awn_scales_with_sampling_frequency() -> None:
    model = fit_noise_model(exact_curve({"Q": 2e-6, "N": 1e-5}))
    assert model.angular_white_noise(100.0).value == pytest.approx(2e-6, rel=1e-6)
    assert model.angular_white_noise(25.0).value == pytest.approx(1e-6, rel=1e-6)


def test_adev_template_verdicts() -> None:
    rate = synthetic_rate(2**16, 0.01, arw=1e-4, rng=np.random.default_rng(2))
    result = allan_deviation(rate, 0.01, grid="octave")
    band = confidence_band(result, 0, 0.95)
    generous = check_adev_template(result, band, np.array([0.01, 100.0]), np.array([1.0, 1e-3]))
    assert generous.verdict is Verdict.PASS
    tight = check_adev_template(result, band, np.array([0.01, 100.0]), np.array([1e-4, 1e-6]))
    assert tight.verdict is Verdict.FAIL
    # A template through the true curve cannot be decided everywhere at 95 %.
    tau = np.array([0.01, 100.0])
    on_curve = check_adev_template(result, band, tau, 1e-4 / np.sqrt(tau))
    assert Verdict.INCONCLUSIVE in on_curve.verdicts


def test_psd_template() -> None:
    arw, dt = 1e-4, 0.01
    rate = synthetic_rate(2**16, dt, arw=arw, rng=np.random.default_rng(3))
    psd = rate_psd(rate, dt, segment_length=1024)
    f = np.array([0.5, 40.0])
    assert check_psd_template(psd, f, np.full(2, 4 * arw**2)).verdict is Verdict.PASS
    assert check_psd_template(psd, f, np.full(2, arw**2)).verdict is Verdict.FAIL


def test_psd_template_bands_and_joint_level() -> None:
    arw, dt = 1e-4, 0.01
    rate = synthetic_rate(2**16, dt, arw=arw, rng=np.random.default_rng(4))
    psd = rate_psd(rate, dt, segment_length=1024)
    f, template = np.array([0.5, 50.0]), np.array([1e-6, 1e-8])  # sloped: f**-1
    # every bin on its own at the plain level is the Welch interval of each bin
    single = check_psd_template(psd, f, template, 0.9, bands_per_decade=None, joint=False)
    low, high = psd.confidence(0.9)
    inside = (psd.frequency >= 0.5) & (psd.frequency <= 50.0)
    np.testing.assert_allclose(single.low, low[inside], rtol=1e-12)
    np.testing.assert_allclose(single.high, high[inside], rtol=1e-12)
    banded = check_psd_template(psd, f, template, 0.9)
    # 10 bands per decade over 2 decades (the lowest bins each their own band)
    assert 19 <= banded.x.size <= 25
    assert banded.point_level == pytest.approx(0.9 ** (1 / banded.x.size))
    # the band limit is the template averaged over the band's bins, which for f**-1 lies
    # above the template at the band's geometric centre
    centre_limit = 1e-6 * (banded.x / 0.5) ** -1.0
    assert np.all(banded.limit >= centre_limit * (1 - 1e-9))
    assert np.all(banded.limit < centre_limit * 1.01)


def test_loglog_interpolation() -> None:
    values = loglog_interpolate(
        np.array([1.0, 100.0]), np.array([1.0, 0.01]), np.array([10.0, 1e3])
    )
    assert values[0] == pytest.approx(0.1)
    assert math.isnan(values[1])


def test_integrated_angle_noise_of_arw() -> None:
    arw, dt = 1e-4, 0.01
    rate = synthetic_rate(2**18, dt, arw=arw, bias=1e-3, rng=np.random.default_rng(4))
    assert integrated_angle_noise(rate, dt, 10.0) == pytest.approx(arw * math.sqrt(10.0), rel=0.1)
    with pytest.raises(AnalysisError):
        integrated_angle_noise(rate, dt, 2000.0)


def test_constant_record_is_refused() -> None:
    curve = allan_deviation(np.full(1000, 3.0), 1.0)
    with pytest.raises(AnalysisError, match="no noise"):
        fit_noise_model(curve)
