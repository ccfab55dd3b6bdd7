"""Rate power spectral density by Welch's method, and its equivalences with the Allan variance.

Clause 5.4.3.2a allows the noise to be specified as a one-sided ("mono lateral") rate PSD
template, and 5.4.3.3b/d measures it by PSD; 5.3b asks the one- or two-sided convention to
be stated. The estimate states its window, segment length and number of averages, and the
equivalent degrees of freedom that its confidence interval rests on. The functions at the end
give each IEEE 952 term's one-sided PSD (Figure 5-4 equivalences) and the Allan variance of
any one-sided PSD, so either formalism can be checked against the other.

Units: rate in rad/s, PSD in (rad/s)**2/Hz, frequency in Hz.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy import integrate, signal

from ecssgyro.analysis.quantiles import chi_square_interval
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError

IntArray = npt.NDArray[np.int64]

_SEGMENTS_PER_BATCH = 64
_MAX_DEFAULT_SEGMENT = 1 << 18


@dataclass(frozen=True)
class RatePsd:
    """A rate PSD estimate, (rad/s)**2/Hz, with how it was made."""

    frequency: FloatArray
    psd: FloatArray
    two_sided: bool
    window: str
    segment_length: int
    overlap: int
    averages: int
    edf: float
    """Equivalent degrees of freedom of each PSD value (chi-square), window overlap included."""
    sample_interval: float

    def confidence(self, level: float = 0.683) -> tuple[FloatArray, FloatArray]:
        """Two-sided chi-square interval of each PSD value at the given level."""
        return chi_square_interval(self.psd, np.full_like(self.psd, self.edf), level)


def default_segment_length(n: int) -> int:
    """A power of two giving at least about 30 averages, at most 2**18 points."""
    length = 1 << max(4, int(math.log2(max(n, 16) / 16)))
    return int(min(length, _MAX_DEFAULT_SEGMENT, n))


def welch_edf(window: FloatArray, step: int, segments: int) -> float:
    """Degrees of freedom of a Welch average of overlapping windowed segments.

    Percival and Walden (1993), eq. 292b: nu = 2 K / (1 + 2 sum_k (1 - k/K) rho(k)**2), with
    rho(k) the overlap correlation of the window with itself shifted by k steps.
    """
    energy = float(np.dot(window, window))
    correction = 0.0
    shift = step
    k = 1
    while shift < window.size and k < segments:
        rho = float(np.dot(window[:-shift], window[shift:])) / energy
        correction += (1.0 - k / segments) * rho * rho
        shift += step
        k += 1
    return 2.0 * segments / (1.0 + 2.0 * correction)


def log_bands(frequency: FloatArray, bands_per_decade: int) -> IntArray:
    """Start index of each log-spaced band of increasing positive frequencies, and the end.

    The band edges are 10**(k / bands_per_decade) Hz; a band holds the bins between two edges,
    so where the bins are sparser than the bands (low frequencies) each bin is its own band.
    """
    if bands_per_decade < 1:
        raise AnalysisError(
            f"{bands_per_decade} bands per decade", hint="give at least one band per decade"
        )
    f = np.asarray(frequency, dtype=np.float64)
    if f.size == 0 or f[0] <= 0 or np.any(np.diff(f) <= 0):
        raise AnalysisError("band averaging needs increasing positive frequencies")
    index = np.floor(bands_per_decade * np.log10(f) + 1e-9).astype(np.int64)
    starts = np.flatnonzero(np.diff(index)) + 1
    return np.concatenate([[0], starts, [f.size]]).astype(np.int64)


def band_edf(result: RatePsd, counts: IntArray) -> FloatArray:
    """Degrees of freedom of the mean of `counts` adjacent bins of a Welch PSD (white noise).

    Adjacent bins of a tapered window are correlated (Hann: the periodograms of neighbours
    correlate 4/9), and so are the same bins of overlapping segments. For Gaussian noise the
    covariance of two periodogram values is |sum_n w[n] w[n + s D] exp(-2 pi i j n / L)|**2
    (normalised), s the segment lag, D the step and j the bin lag, so the mean of M bins over
    K segments has nu = 2 (M K)**2 / sum_{s, j} (K - |s|) (M - |j|) c(s, j). With M = 1 this is
    `welch_edf`. Exact for white noise; for a PSD smooth across the band it stays close.
    """
    length = result.segment_length
    step = length - result.overlap
    segments = result.averages
    window = signal.get_window(result.window, length)
    energy = float(np.dot(window, window))
    widest = int(np.max(counts))
    lags = min(widest, length // 2)
    weighted = np.zeros(lags)
    shift, lag = 0, 0
    while shift < length and lag < segments:
        product = window[: length - shift] * window[shift:]
        spectrum = np.abs(np.fft.fft(product, n=length)[:lags]) ** 2 / energy**2
        weighted += (segments - lag) * (1.0 if lag == 0 else 2.0) * spectrum
        shift += step
        lag += 1
    # sum_{|j| < M} (M - |j|) c_j = M c_0 + 2 sum_{j=1}^{M-1} (M - j) c_j, for every M at once
    j = np.arange(lags, dtype=np.float64)
    cumulative = np.concatenate([[0.0], np.cumsum(weighted[1:])])
    moment = np.concatenate([[0.0], np.cumsum(j[1:] * weighted[1:])])
    m = np.asarray(counts, dtype=np.int64)
    top = np.minimum(m, lags) - 1
    total = m * weighted[0] + 2.0 * (m * cumulative[top] - moment[top])
    return np.asarray(2.0 * (m * segments) ** 2 / total, dtype=np.float64)


def rate_psd(
    rate: FloatArray,
    sample_interval: float,
    *,
    segment_length: int | None = None,
    window: str = "hann",
    overlap: float = 0.5,
    two_sided: bool = False,
) -> RatePsd:
    """Welch PSD of a rate series (rad/s), one-sided unless `two_sided`.

    The segments are processed in batches so that a long memory-mapped record never has to
    be held as overlapping copies; the result equals one `scipy.signal.welch` call.
    A two-sided PSD is returned on frequencies from -fs/2 to fs/2 with half the density.
    """
    n = int(rate.shape[0])
    length = default_segment_length(n) if segment_length is None else int(segment_length)
    if length < 4 or length > n:
        raise AnalysisError(
            f"segment length {length} does not fit a record of {n} samples",
            hint="choose a segment shorter than the record",
        )
    noverlap = round(overlap * length)
    step = length - noverlap
    segments = 1 + (n - length) // step
    fs = 1.0 / sample_interval
    total: FloatArray | None = None
    frequency: FloatArray | None = None
    for first in range(0, segments, _SEGMENTS_PER_BATCH):
        count = min(_SEGMENTS_PER_BATCH, segments - first)
        begin = first * step
        end = begin + (count - 1) * step + length
        chunk = np.asarray(rate[begin:end], dtype=np.float64)
        frequency, part = signal.welch(
            chunk, fs=fs, window=window, nperseg=length, noverlap=noverlap, detrend="constant"
        )
        total = part * count if total is None else total + part * count
    assert total is not None and frequency is not None
    psd = total / segments
    edf = welch_edf(signal.get_window(window, length), step, segments)
    if two_sided:
        half = psd / 2.0
        half[0] = psd[0]
        if length % 2 == 0:
            half[-1] = psd[-1]
        frequency = np.concatenate([-frequency[:0:-1], frequency])
        psd = np.concatenate([half[:0:-1], half])
    return RatePsd(
        frequency=np.asarray(frequency, dtype=np.float64),
        psd=np.asarray(psd, dtype=np.float64),
        two_sided=two_sided,
        window=window,
        segment_length=length,
        overlap=noverlap,
        averages=segments,
        edf=edf,
        sample_interval=float(sample_interval),
    )


# --- Figure 5-4 equivalences (one-sided rate PSD <-> IEEE 952 terms) ------------------------


def term_psd(
    term: str, coefficient: float, frequency: FloatArray, sample_interval: float
) -> FloatArray:
    """One-sided rate PSD of one IEEE 952 term, (rad/s)**2/Hz.

    Q (white angle, sampled every dt): 2 (2 pi f)**2 Q**2 dt; N: 2 N**2; B: B**2 / (pi f);
    K: 2 K**2 / (2 pi f)**2; R: 2 R**2 / (2 pi f)**3.
    """
    f = np.asarray(frequency, dtype=np.float64)
    w = 2.0 * math.pi * f
    c2 = coefficient * coefficient
    with np.errstate(divide="ignore"):
        if term == "Q":
            return 2.0 * w * w * c2 * sample_interval
        if term == "N":
            return np.full_like(f, 2.0 * c2)
        if term == "B":
            return np.asarray(c2 / (math.pi * f), dtype=np.float64)
        if term == "K":
            return np.asarray(2.0 * c2 / (w * w), dtype=np.float64)
        if term == "R":
            return np.asarray(2.0 * c2 / (w * w * w), dtype=np.float64)
    raise AnalysisError(f"unknown noise term '{term}'", hint="use Q, N, B, K or R")


def coefficient_from_psd(term: str, frequency: float, psd: float, sample_interval: float) -> float:
    """The IEEE 952 coefficient whose one-sided PSD is `psd` at `frequency` (term_psd inverted)."""
    unit_level = float(term_psd(term, 1.0, np.array([frequency]), sample_interval)[0])
    return math.sqrt(psd / unit_level)


def allan_variance_of_psd(one_sided: FloatArray, frequency: FloatArray, tau: float) -> float:
    """Allan variance at tau of a tabulated one-sided rate PSD (IEEE 952 transfer function).

    sigma**2(tau) = 2 * integral S(f) sin(pi f tau)**4 / (pi f tau)**2 df.
    """
    f = np.asarray(frequency, dtype=np.float64)
    keep = f > 0
    x = math.pi * f[keep] * tau
    kernel = np.sin(x) ** 4 / (x * x)
    return float(2.0 * integrate.trapezoid(one_sided[keep] * kernel, f[keep]))


def integrated_psd(result: RatePsd, f_low: float, f_high: float, *, angle: bool = False) -> float:
    """Power of the rate (rad/s)**2, or of the angle rad**2, in the band [f_low, f_high] Hz.

    5.4.3.2b note 3: the one-sided PSD is integrated over the band; for the angle the rate PSD
    is divided by (2 pi f)**2 first. A two-sided result is folded back to one side.
    """
    if not 0.0 <= f_low < f_high:
        raise AnalysisError(f"band {f_low}..{f_high} Hz is empty", hint="give f_low < f_high")
    f, s = result.frequency, result.psd
    if result.two_sided:
        keep = f >= 0
        f, s = f[keep], s[keep] * np.where(f[keep] > 0, 2.0, 1.0)
    band = (f >= f_low) & (f <= f_high)
    if angle:
        band &= f > 0
    if np.count_nonzero(band) < 2:
        raise AnalysisError(
            f"band {f_low}..{f_high} Hz holds fewer than two PSD points",
            hint="widen the band or use longer segments",
        )
    values = s[band] / (2.0 * math.pi * f[band]) ** 2 if angle else s[band]
    return float(integrate.trapezoid(values, f[band]))
