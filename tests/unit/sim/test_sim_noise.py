"""Noise generators against the IEEE 952 Allan deviation closed forms (DESIGN.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from _sim_helpers import oadev
from scipy import signal

from ecssgyro.sim import noise

DEG_H = math.pi / 180.0 / 3600.0


def test_arw_level_at_one_second() -> None:
    dt, arw = 0.01, 0.15 * math.pi / 180.0 / 60.0  # 0.15 deg/sqrt(h) in rad/sqrt(s)
    rate = noise.white_rate(400_000, dt, arw, np.random.default_rng(1))
    # sigma(tau) = N / sqrt(tau): at tau = 1 s the ADEV reads N (EDF ~ 4000: about 2 %).
    assert oadev(rate, dt, 100) == pytest.approx(arw, rel=0.06)
    assert oadev(rate, dt, 400) == pytest.approx(arw / 2.0, rel=0.08)


def test_white_rate_psd_level() -> None:
    """One-sided PSD of white rate is 2 N^2 (DESIGN.md)."""
    dt, arw = 0.1, 1e-4
    rate = noise.white_rate(200_000, dt, arw, np.random.default_rng(2))
    assert np.var(rate) * 2.0 * dt == pytest.approx(2.0 * arw**2, rel=0.02)


def _flicker(n: int, b: float, seed: int) -> np.ndarray:
    return noise.FlickerGenerator.for_record(n, b, np.random.default_rng(seed)).next(n)


@pytest.mark.parametrize("n", [1000, 86_400, 2**17, 86_400_000])
def test_flicker_cascade_response_is_kasdins_closed_form(n: int) -> None:
    """|H|^2 of the cascade against Kasdin's 1/|2 sin(pi f)|, from 1/n to Nyquist."""
    poles, zeros, gain = noise.flicker_design(n)
    f = np.logspace(math.log10(1.0 / n), math.log10(0.5), 3000)
    z = np.exp(-2j * np.pi * f)
    h = np.ones_like(z)
    for p, q in zip(poles, zeros, strict=True):
        h *= (1.0 - q * z) / (1.0 - p * z)
    error_db = 10.0 * np.log10(gain**2 * np.abs(h) ** 2 * np.abs(2.0 * np.sin(np.pi * f)))
    assert np.max(np.abs(error_db)) < 0.02
    assert noise.flicker_ripple_db(n) == pytest.approx(np.max(np.abs(error_db)), abs=2e-3)


def test_flicker_kernel_impulse_response_matches_the_design() -> None:
    """The compiled recursion is the designed filter: its impulse response's spectrum."""
    n = 1000
    poles, zeros, gain = noise.flicker_design(n)
    impulse = np.zeros(1 << 21)
    impulse[0] = 1.0
    noise._cascade(impulse, poles, zeros, np.zeros((poles.size, 2)))
    spectrum = np.abs(np.fft.rfft(impulse)) ** 2
    f = np.fft.rfftfreq(impulse.size)
    pick = (f >= 1.0 / n) & (f <= 0.5)
    kasdin = 1.0 / np.abs(2.0 * np.sin(np.pi * f[pick]))
    assert np.max(np.abs(10.0 * np.log10(gain**2 * spectrum[pick] / kasdin))) < 0.03


def test_flicker_psd_is_b_squared_over_pi_f() -> None:
    """Welch PSD of generated flicker against the IEEE 952 one-sided B^2 / (pi f)."""
    b, n = 2.0, 2**20
    psds = [signal.welch(_flicker(n, b, seed), fs=1.0, nperseg=2**14)[1] for seed in range(4)]
    f = signal.welch(np.zeros(n), fs=1.0, nperseg=2**14)[0]
    level = np.mean(psds, axis=0) * np.pi * f / b**2
    for low, high in ((1e-3, 1e-2), (1e-2, 1e-1), (1e-1, 0.25)):
        band = (f >= low) & (f < high)
        assert np.mean(level[band]) == pytest.approx(1.0, rel=0.08)


def test_flicker_floor_is_0664_b() -> None:
    b = 0.5 * DEG_H
    dt = 1.0
    floors = []
    for seed in range(4):
        rate = _flicker(2**17, b, seed)
        floors += [oadev(rate, dt, m) for m in (10, 30, 100)]
    expected = math.sqrt(2.0 * math.log(2.0) / math.pi) * b  # 0.664 B
    assert np.mean(floors) == pytest.approx(expected, rel=0.08)
    assert max(floors) < 1.3 * expected and min(floors) > 0.7 * expected


def test_flicker_is_flat_over_decades() -> None:
    """True 1/f: the ADEV does not fall between tau = 10 and 1000 (a Gauss-Markov would)."""
    b = 1.0
    low, high = [], []
    for seed in range(4):
        rate = _flicker(2**17, b, 10 + seed)
        low.append(oadev(rate, 1.0, 10))
        high.append(oadev(rate, 1.0, 1000))
    assert np.mean(high) / np.mean(low) == pytest.approx(1.0, abs=0.2)


def test_flicker_in_chunks_equals_whole() -> None:
    whole = _flicker(50_000, 1.0, 7)
    generator = noise.FlickerGenerator.for_record(50_000, 1.0, np.random.default_rng(7))
    parts = [generator.next(count) for count in (1, 12_345, 0, 37_654)]
    assert np.array_equal(np.concatenate(parts), whole)


def test_rrw_level_at_three_seconds() -> None:
    dt, k = 0.01, 2e-6
    levels = [
        oadev(noise.random_walk_rate(300_000, dt, k, np.random.default_rng(s)), dt, 300)
        for s in range(3)
    ]
    # sigma(tau) = K sqrt(tau / 3): at tau = 3 s it reads K.
    assert np.mean(levels) == pytest.approx(k, rel=0.08)


def test_awn_slope_minus_one() -> None:
    q, dt = 1e-6, 0.1
    angle = noise.white_angle(200_001, q, np.random.default_rng(4))
    rate = np.diff(angle) / dt
    for m in (1, 10):
        tau = m * dt
        assert oadev(rate, dt, m) == pytest.approx(math.sqrt(3.0) * q / tau, rel=0.05)


def test_rate_ramp_adev() -> None:
    r, dt = 1e-6, 0.1
    t = np.arange(100_000) * dt
    # sigma(tau) = R tau / sqrt(2)
    assert oadev(noise.rate_ramp(t, r), dt, 100) == pytest.approx(r * 10.0 / math.sqrt(2), 1e-9)


def test_quantisation_on_cumulated_angle_bounds_total_error() -> None:
    """Whatever the length, the total angle error stays within one LSB (half, by rounding)."""
    lsb = 1e-6
    rng = np.random.default_rng(5)
    increments = rng.uniform(-3e-6, 5e-6, 1_000_000)
    exact = np.cumsum(increments)
    counted = noise.quantise_cumulated(exact, lsb)
    quantised_increments = np.diff(np.concatenate(([0.0], counted)))
    error = np.cumsum(quantised_increments) - exact
    assert np.max(np.abs(error)) <= 0.5 * lsb * (1 + 1e-6)
    # Quantising each increment instead lets the error walk away: the test can tell them apart.
    naive = np.cumsum(np.floor(increments / lsb + 0.5) * lsb) - exact
    assert np.max(np.abs(naive)) > 10 * lsb
    # Every increment is a whole number of LSBs.
    assert np.allclose(quantised_increments / lsb, np.round(quantised_increments / lsb))


def test_quantisation_noise_level() -> None:
    """Angle quantisation acts as white angle noise of std LSB / sqrt(12)."""
    lsb = 1.0
    rng = np.random.default_rng(6)
    exact = np.cumsum(rng.uniform(0.0, 10.0, 200_000))
    err = noise.quantise_cumulated(exact, lsb) - exact
    assert np.std(err) == pytest.approx(lsb / math.sqrt(12.0), rel=0.02)


def test_zero_coefficients_give_zero() -> None:
    rng = np.random.default_rng(0)
    assert not noise.white_rate(10, 0.1, 0.0, rng).any()
    assert not _flicker(10, 0.0, 0).any()
    assert not noise.random_walk_rate(10, 0.1, 0.0, rng).any()
    assert noise.quantise_cumulated(np.array([0.3]), None)[0] == 0.3
