"""Noise generators of the FMM (5.5f12): pure numpy, SI floats in and out.

Each generator gives the discrete-time process whose rate Allan deviation has the IEEE 952
asymptote of its coefficient (DESIGN.md, "Noise facts"):

* ARW N: white rate of standard deviation N sqrt(fs): ADEV N / sqrt(tau);
* AWN Q: white angle error of standard deviation Q: ADEV sqrt(3) Q / tau;
* rate flicker B: true 1/f rate by Kasdin's fractional-difference filter with driving
  variance B^2, one-sided PSD B^2 / (pi f): ADEV floor sqrt(2 ln 2 / pi) B = 0.664 B;
* RRW K: random walk of the rate with steps K sqrt(dt): ADEV K sqrt(tau / 3);
* rate ramp R: R t: ADEV R tau / sqrt(2);
* angle quantisation: the cumulated angle is rounded to the LSB, so the error on the total
  angle never exceeds half an LSB whatever the record length.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import scipy.fft

FloatArray = npt.NDArray[np.float64]


def white_rate(n: int, dt: float, arw: float, rng: np.random.Generator) -> FloatArray:
    """Angular random walk: white rate samples of standard deviation N / sqrt(dt)."""
    if arw == 0.0:
        return np.zeros(n)
    return np.asarray(rng.standard_normal(n) * (arw / np.sqrt(dt)), dtype=np.float64)


def white_angle(n: int, awn: float, rng: np.random.Generator) -> FloatArray:
    """Angular white noise: an angle error of standard deviation Q on each output sample."""
    if awn == 0.0:
        return np.zeros(n)
    return rng.standard_normal(n) * awn


def kasdin_coefficients(n: int, alpha: float = 1.0) -> FloatArray:
    """Impulse response of Kasdin's 1/f^alpha filter: h0 = 1, h_k = h_(k-1) (k-1+a/2) / k."""
    k = np.arange(1, n, dtype=np.float64)
    h = np.empty(n)
    h[0] = 1.0
    h[1:] = np.cumprod((k - 1.0 + alpha / 2.0) / k)
    return h


def flicker_rate(n: int, bias_instability: float, rng: np.random.Generator) -> FloatArray:
    """True 1/f rate noise of coefficient B (Kasdin 1995), by FFT convolution.

    The driving white noise has variance B^2 whatever the sample interval, which gives the
    one-sided PSD B^2/(pi f) down to the record's lowest frequency.
    """
    if bias_instability == 0.0 or n == 0:
        return np.zeros(n)
    size = scipy.fft.next_fast_len(2 * n, real=True)
    drive = rng.standard_normal(n) * bias_instability
    spectrum = scipy.fft.rfft(kasdin_coefficients(n), size) * scipy.fft.rfft(drive, size)
    return np.asarray(scipy.fft.irfft(spectrum, size)[:n], dtype=np.float64)


def random_walk_rate(n: int, dt: float, rrw: float, rng: np.random.Generator) -> FloatArray:
    """Rate random walk: the rate wanders by steps of standard deviation K sqrt(dt)."""
    if rrw == 0.0:
        return np.zeros(n)
    return np.cumsum(rng.standard_normal(n) * (rrw * np.sqrt(dt)))


def rate_ramp(t: FloatArray, ramp: float) -> FloatArray:
    """Rate ramp: a rate growing linearly in time, R t."""
    return ramp * t


def quantise_cumulated(theta: FloatArray, lsb: float | None) -> FloatArray:
    """Round the cumulated angle to the LSB (the counter); increments are its differences.

    Carrying the quantisation on the cumulated angle, not on each increment, keeps the error
    of the total angle within half an LSB (5.4.11).
    """
    if lsb is None or lsb == 0.0:
        return theta
    return np.floor(theta / lsb + 0.5) * lsb
