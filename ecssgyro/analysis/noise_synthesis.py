"""Synthetic gyro rate noise with known IEEE 952 coefficients, for checks and demonstrations.

Each term is generated the way DESIGN.md gives it, at the sampling frequency fs = 1/dt:
white angle error of standard deviation Q (its rate is the difference over dt), white rate
of standard deviation N sqrt(fs), Kasdin's discrete 1/f (alpha = 1) flicker of innovation
variance B**2, a rate random walk of step K sqrt(dt), and a ramp of slope R. SI in and out.
"""

from __future__ import annotations

import numpy as np
from scipy import fft

from ecssgyro.core.arrays import FloatArray


def kasdin_flicker(
    n: int, variance: float, rng: np.random.Generator, alpha: float = 1.0
) -> FloatArray:
    """Discrete power-law noise of PSD ~ 1/f**alpha (Kasdin 1995), by FFT convolution.

    The impulse response is h_0 = 1, h_k = h_{k-1} (k - 1 + alpha/2) / k; the innovations are
    white with the given variance. For alpha = 1 and variance B**2 the one-sided PSD is
    B**2 / (pi f), the flicker term of IEEE 952.
    """
    k = np.arange(1, n, dtype=np.float64)
    response = np.empty(n, dtype=np.float64)
    response[0] = 1.0
    response[1:] = np.cumprod((k - 1.0 + alpha / 2.0) / k)
    white = rng.normal(0.0, np.sqrt(variance), n)
    size = fft.next_fast_len(2 * n, real=True)
    spectrum = fft.rfft(response, size) * fft.rfft(white, size)
    return np.asarray(fft.irfft(spectrum, size)[:n], dtype=np.float64)


def synthetic_rate(
    n: int,
    sample_interval: float,
    *,
    quantisation: float = 0.0,
    arw: float = 0.0,
    bias_instability: float = 0.0,
    rrw: float = 0.0,
    rate_ramp: float = 0.0,
    bias: float = 0.0,
    rng: np.random.Generator | None = None,
) -> FloatArray:
    """A rate record (rad/s) whose Allan variance is that of Q, N, B, K, R (SI units).

    quantisation Q in rad, arw N in rad/sqrt(s), bias_instability B in rad/s, rrw K in
    rad/s**1.5, rate_ramp R in rad/s**2.
    """
    rng = np.random.default_rng() if rng is None else rng
    dt = float(sample_interval)
    rate = np.full(n, float(bias), dtype=np.float64)
    if quantisation:
        angle_error = rng.normal(0.0, quantisation, n + 1)
        rate += np.diff(angle_error) / dt
    if arw:
        rate += rng.normal(0.0, arw / np.sqrt(dt), n)
    if bias_instability:
        rate += kasdin_flicker(n, bias_instability**2, rng)
    if rrw:
        rate += np.cumsum(rng.normal(0.0, rrw * np.sqrt(dt), n))
    if rate_ramp:
        rate += rate_ramp * dt * np.arange(n, dtype=np.float64)
    return rate
