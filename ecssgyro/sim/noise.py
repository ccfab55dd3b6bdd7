"""Noise generators of the FMM (5.5f12): SI floats in and out, chunk by chunk where long.

Each generator gives the discrete-time process whose rate Allan deviation has the IEEE 952
asymptote of its coefficient (DESIGN.md, "Noise facts"):

* ARW N: white rate of standard deviation N sqrt(fs): ADEV N / sqrt(tau);
* AWN Q: white angle error of standard deviation Q: ADEV sqrt(3) Q / tau;
* rate flicker B: true 1/f rate, one-sided PSD B^2 / (pi f) from the record's lowest
  frequency to Nyquist (the PSD of Kasdin's fractional-difference filter with driving
  variance B^2, to 0.012 dB), streamed through a pole-zero cascade: ADEV floor
  sqrt(2 ln 2 / pi) B = 0.664 B;
* RRW K: random walk of the rate with steps K sqrt(dt): ADEV K sqrt(tau / 3);
* rate ramp R: R t: ADEV R tau / sqrt(2);
* angle quantisation: the cumulated angle is rounded to the LSB, so the error on the total
  angle never exceeds half an LSB whatever the record length.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from ecssgyro.core.arrays import FloatArray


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


#: Sections per decade of the flicker cascade: two keep its PSD within 0.012 dB of Kasdin's.
FLICKER_SECTIONS_PER_DECADE = 2
#: Frequency of the cascade's highest pole, as a fraction of the sampling frequency.
FLICKER_TOP_POLE = 0.4


@dataclass
class FlickerGenerator:
    """True 1/f rate noise of coefficient B, generated in chunks with constant memory.

    A cascade of first-order pole-zero sections, two per decade from a decade and a half
    below the record's lowest frequency up to Nyquist, driven by white noise: each section adds a
    half-decade step of -20 dB/decade, so their product falls as f^(-1/2) in amplitude
    (the classic rational approximation of the half-integrator, Corsini and Saletti 1988).
    Its one-sided PSD follows Kasdin's discrete 1/f, B^2 / (2 pi f_s |sin(pi f / f_s)|)
    ~ B^2 / (pi f), within `flicker_ripple_db` (0.012 dB) from the record's lowest frequency
    to Nyquist, where one FFT over the whole record would need gigabytes. The filter state
    carries from chunk to chunk, so chunked and whole generation are identical; it starts
    from rest, as Kasdin's filter does.
    """

    bias_instability: float
    poles: FloatArray
    zeros: FloatArray
    gain: float
    rng: np.random.Generator
    state: FloatArray  # per section: last input, last output

    @classmethod
    def for_record(
        cls, n: int, bias_instability: float, rng: np.random.Generator
    ) -> FlickerGenerator:
        poles, zeros, gain = flicker_design(n)
        return cls(bias_instability, poles, zeros, gain, rng, np.zeros((poles.size, 2)))

    def next(self, count: int) -> FloatArray:
        """The next `count` samples of the rate noise."""
        drive = self.rng.standard_normal(count)
        _cascade(drive, self.poles, self.zeros, self.state)
        drive *= self.gain * self.bias_instability
        return drive


def flicker_design(n: int) -> tuple[FloatArray, FloatArray, float]:
    """Poles, zeros (z-plane) and gain of the 1/f cascade for a record of n samples.

    Frequencies are in units of the sampling frequency, so one design serves every rate.
    The gain makes the geometric mean of |H|^2 over the band equal Kasdin's.
    """
    ratio = 10.0 ** (1.0 / FLICKER_SECTIONS_PER_DECADE)
    lowest = 0.03 / max(n, 1)  # a decade and a half below the record's lowest frequency
    count = math.floor(math.log(FLICKER_TOP_POLE / lowest, ratio)) + 1
    pole_frequencies = FLICKER_TOP_POLE / ratio ** np.arange(count)
    poles = np.exp(-2.0 * np.pi * pole_frequencies)
    zeros = np.exp(-2.0 * np.pi * pole_frequencies * math.sqrt(ratio))
    f = _band(n)
    log_ratio = np.log(kasdin_power(f)) - np.log(cascade_power(poles, zeros, f))
    return poles, zeros, float(np.exp(0.5 * np.mean(log_ratio)))


def _band(n: int) -> FloatArray:
    """Log-spaced frequencies (in units of f_s) from the record's lowest to Nyquist."""
    return np.logspace(math.log10(1.0 / max(n, 2)), math.log10(0.5), 2000)


def kasdin_power(f: FloatArray) -> FloatArray:
    """|H|^2 of Kasdin's 1/f filter (1 - z^-1)^(-1/2) at frequencies in units of f_s."""
    return 1.0 / np.abs(2.0 * np.sin(np.pi * f))


def cascade_power(poles: FloatArray, zeros: FloatArray, f: FloatArray) -> FloatArray:
    """|H|^2 of the cascade of sections (1 - q z^-1) / (1 - p z^-1)."""
    z = np.exp(-2j * np.pi * f)[:, None]
    return np.asarray(np.prod(np.abs((1.0 - zeros * z) / (1.0 - poles * z)) ** 2, axis=1))


def flicker_ripple_db(n: int) -> float:
    """The largest deviation, in dB, of the cascade's PSD from Kasdin's over the band."""
    poles, zeros, gain = flicker_design(n)
    f = _band(n)
    error = 10.0 * np.log10(gain**2 * cascade_power(poles, zeros, f) / kasdin_power(f))
    return float(np.max(np.abs(error)))


@numba.njit(cache=True, nogil=True)
def _cascade(x: FloatArray, poles: FloatArray, zeros: FloatArray, state: FloatArray) -> None:
    """Filter x in place through the sections y[k] = x[k] - q x[k-1] + p y[k-1]."""
    sections = poles.shape[0]
    for k in range(x.shape[0]):
        value = x[k]
        for i in range(sections):
            out = value - zeros[i] * state[i, 0] + poles[i] * state[i, 1]
            state[i, 0] = value
            state[i, 1] = out
            value = out
        x[k] = value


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
