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

from typing import Any

import numpy as np
import numpy.typing as npt
import scipy.fft
import scipy.special

FloatArray = npt.NDArray[np.float64]
#: Double, or single precision for the long flicker series.
RealArray = npt.NDArray[np.floating[Any]]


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


def kasdin_coefficients(n: int, alpha: float = 1.0, dtype: type = np.float64) -> RealArray:
    """Impulse response of Kasdin's 1/f^alpha filter: h0 = 1, h_k = h_(k-1) (k-1+a/2) / k.

    Up to `SINGLE_PRECISION_FLICKER` taps by the recursion itself; beyond, by its closed form
    h_k = Gamma(k + a/2) / (Gamma(a/2) Gamma(k + 1)), block by block in `dtype`, so that a
    long kernel needs no double-precision copy.
    """
    if n <= SINGLE_PRECISION_FLICKER:
        k = np.arange(1, n, dtype=np.float64)
        h = np.empty(n)
        h[0] = 1.0
        h[1:] = np.cumprod((k - 1.0 + alpha / 2.0) / k)
        return np.asarray(h, dtype=dtype)
    out: RealArray = np.empty(n, dtype=dtype)
    block = 1 << 20
    for start in range(0, n, block):
        k = np.arange(start, min(n, start + block), dtype=np.float64)
        log_h = (
            scipy.special.gammaln(k + alpha / 2.0)
            - scipy.special.gammaln(alpha / 2.0)
            - scipy.special.gammaln(k + 1.0)
        )
        out[start : start + k.size] = np.exp(log_h)
    return out


#: Above this many samples the flicker FFT runs in single precision, halving its memory
#: (a day at 1 kHz would otherwise need about 5 GB); the noise is unchanged to 1e-6.
SINGLE_PRECISION_FLICKER = 1 << 22


def flicker_rate(n: int, bias_instability: float, rng: np.random.Generator) -> RealArray:
    """True 1/f rate noise of coefficient B (Kasdin 1995), by FFT convolution.

    The driving white noise has variance B^2 whatever the sample interval, which gives the
    one-sided PSD B^2/(pi f) down to the record's lowest frequency. Above
    `SINGLE_PRECISION_FLICKER` samples the work (and the result) is single precision.
    """
    if bias_instability == 0.0 or n == 0:
        return np.zeros(n)
    size = scipy.fft.next_fast_len(2 * n, real=True)
    single = n > SINGLE_PRECISION_FLICKER
    dtype = np.float32 if single else np.float64
    drive: Any = rng.standard_normal(n).astype(dtype, copy=False)
    spectrum: Any = scipy.fft.rfft(drive, size)
    del drive
    kernel: Any = kasdin_coefficients(n, dtype=dtype)
    kernel_spectrum: Any = scipy.fft.rfft(kernel, size)
    del kernel
    spectrum *= kernel_spectrum
    del kernel_spectrum
    convolved: Any = scipy.fft.irfft(spectrum, size, overwrite_x=True)
    del spectrum
    out: RealArray = np.array(convolved[:n], dtype=dtype)  # a copy: the 2n array is freed
    del convolved
    out *= bias_instability
    return out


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
