"""Noise coefficients Q, N, B, K, R from the Allan variance, and template checks (5.4.3).

The Allan variance of the rate is the sum of the IEEE 952 terms,

    sigma**2(tau) = 3 Q**2 / tau**2 + N**2 / tau + (2 ln 2 / pi) B**2
                    + K**2 tau / 3 + R**2 tau**2 / 2,

linear in the squared coefficients. They are fitted by non-negative least squares, so no term
comes out negative or NaN, each point weighted by its chi-square standard deviation: the sum
over the terms of sqrt(2 / EDF) times the term's share, with the Greenhall-Riley EDF of that
term's noise type, iterated from the model. Neighbouring taus of a dense grid share most of
their data, so the covariance of the solution is a sandwich with a model correlation of the
points (per noise type, measured by simulation). A term whose interval reaches zero is not
observable in this record and is reported as an upper bound (5.4.3.2b lists the six
contributors a spec may limit).

The slope method of IEEE 952 (read each term where the curve has its slope) is given as a
cross-check. Templates of ADEV (5.4.3.2a.2) are checked point by point with the confidence
interval the spec's confidence level asks for (5.4.3.1a); PSD templates (5.4.3.2a.1) in
log-spaced bands of averaged bins, with intervals that hold jointly at that level.

SI in and out: Q rad, N rad/s**0.5, B rad/s, K rad/s**1.5, R rad/s**2, tau s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
from scipy import optimize

from ecssgyro.analysis.allan import (
    ALPHA_OF_TERM,
    AllanDeviation,
    ConfidenceBand,
    edf_of,
)
from ecssgyro.analysis.quantiles import chi2_ppf, chi_square_interval, norm_ppf
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError

if TYPE_CHECKING:
    from ecssgyro.analysis.psd import RatePsd

TERMS = ("Q", "N", "B", "K", "R")
#: SI unit of each coefficient.
SI_UNITS = {"Q": "rad", "N": "rad/s**0.5", "B": "rad/s", "K": "rad/s**1.5", "R": "rad/s**2"}
#: Slope of each term on the log-log ADEV plot.
SLOPES = {"Q": -1.0, "N": -0.5, "B": 0.0, "K": 0.5, "R": 1.0}
#: The terms that are noise, whose share of a point scatters as a chi-square; the rate ramp
#: R is deterministic (IEEE 952), its share does not scatter of itself.
RANDOM_TERMS = ("Q", "N", "B", "K")
FLICKER_FLOOR = math.sqrt(2.0 * math.log(2.0) / math.pi)  # 0.664: ADEV floor / B


def basis(tau: FloatArray) -> FloatArray:
    """Allan variance of each term with unit coefficient: columns Q, N, B, K, R."""
    t = np.asarray(tau, dtype=np.float64)
    return np.column_stack(
        [3.0 / t**2, 1.0 / t, np.full_like(t, 2.0 * math.log(2.0) / math.pi), t / 3.0, t**2 / 2.0]
    )


@dataclass(frozen=True)
class Coefficient:
    """One noise term: value with its interval, or an upper bound when not observable.

    For an observable term `value` is the fit and [low, high] its interval at `level`; for a
    term the record cannot show, `observable` is False, `value` and `high` are the upper bound
    and `low` is 0. `slope_value` is the slope-method reading (None where the curve never
    shows the term's slope).
    """

    name: str
    value: float
    low: float
    high: float
    observable: bool
    level: float
    slope_value: float | None = None

    @property
    def unit(self) -> str:
        return SI_UNITS[self.name]


@dataclass(frozen=True)
class NoiseModel:
    """The fitted IEEE 952 model and the tau range it was fitted on."""

    coefficients: dict[str, Coefficient]
    squared: FloatArray
    """Fitted squared coefficients Q**2, N**2, B**2, K**2, R**2 (the least-squares solution)."""
    covariance: FloatArray
    tau_min: float
    tau_max: float
    level: float
    sample_interval: float

    def allan_variance(self, tau: FloatArray) -> FloatArray:
        return np.asarray(basis(tau) @ self.squared, dtype=np.float64)

    def allan_deviation(self, tau: FloatArray) -> FloatArray:
        return np.sqrt(self.allan_variance(tau))

    def term_deviation(self, term: str, tau: FloatArray) -> FloatArray:
        """The asymptote of one term, rad/s."""
        k = TERMS.index(term)
        return np.asarray(np.sqrt(basis(tau)[:, k] * self.squared[k]), dtype=np.float64)

    def dominant_alpha(self, tau: FloatArray) -> npt.NDArray[np.int64]:
        """Power-law exponent of the term that dominates the model at each tau (for the EDF)."""
        contributions = basis(tau) * self.squared
        dominant = np.argmax(contributions, axis=1)
        table = np.array([ALPHA_OF_TERM[t] for t in TERMS], dtype=np.int64)
        return np.asarray(table[dominant], dtype=np.int64)

    def angular_white_noise(self, sampling_frequency: float) -> Coefficient:
        """Angular white noise at a sampling frequency (5.4.3.2b.1), rad.

        The Q term of the record is white angle noise of standard deviation Q at the record's
        rate 1/dt; white angle noise read at fs has standard deviation Q sqrt(fs dt).
        """
        if sampling_frequency <= 0:
            raise AnalysisError(f"sampling frequency {sampling_frequency} Hz is not positive")
        scale = math.sqrt(sampling_frequency * self.sample_interval)
        q = self.coefficients["Q"]
        return Coefficient(
            "Q",
            q.value * scale,
            q.low * scale,
            q.high * scale,
            q.observable,
            q.level,
            None if q.slope_value is None else q.slope_value * scale,
        )


@dataclass(frozen=True)
class ExtraPoints:
    """Points of another estimator of the Allan variance, appended to the curve for the fit.

    `design` holds the expected value of the estimator for each term with unit coefficient
    (columns Q, N, B, K, R) and `term_edf` its EDF when that term alone is present, so a
    biased estimator (Theo1) is fitted as it is, without a bias correction.
    """

    estimator: str
    tau: FloatArray
    variance: FloatArray
    design: FloatArray
    term_edf: FloatArray
    correlation_tau: FloatArray
    """The Allan tau each point correlates with best, for the covariance model."""


def fit_noise_model(
    result: AllanDeviation,
    *,
    tau_min: float | None = None,
    tau_max: float | None = None,
    level: float = 0.683,
    terms: tuple[str, ...] = TERMS,
    iterations: int = 4,
    extra: ExtraPoints | None = None,
) -> NoiseModel:
    """Fit Q, N, B, K, R to an Allan deviation curve over [tau_min, tau_max].

    The default range is the whole curve (which `allan_deviation` limits to T/9). `terms`
    restricts the model (the others are fixed at zero and reported as not observable).
    `extra` appends the points of a long-tau estimator (`long_tau`), weighted by their own
    EDF and correlated with the rest by the same model; the fit then ends at its last tau.
    """
    tau = result.tau
    low = tau[0] if tau_min is None else tau_min
    high = tau[-1] if tau_max is None else tau_max
    inside = (tau >= low * (1 - 1e-12)) & (tau <= high * (1 + 1e-12))
    if np.count_nonzero(inside) < 3:
        raise AnalysisError(
            f"only {np.count_nonzero(inside)} Allan points between {low:g} s and {high:g} s",
            hint="widen the fit range or use a denser tau grid",
        )
    t = tau[inside]
    measured = result.variance[inside]
    if not np.all(measured > 0.0):
        raise AnalysisError(
            "the Allan variance is zero at some tau: the record shows no noise there",
            hint="check that the output column is not constant or saturated",
        )
    design = basis(t)
    sub = _subset(result, inside)
    # EDF of each point as if one term alone were present (Greenhall-Riley, per noise type).
    edf_by_alpha = {a: edf_of(sub, a) for a in sorted(set(ALPHA_OF_TERM.values()))}
    term_edf = np.column_stack([edf_by_alpha[ALPHA_OF_TERM[name]] for name in TERMS])
    correlated_tau, joined = t, None
    if extra is not None:
        joined = np.arange(t.size + extra.tau.size) >= t.size
        correlated_tau = np.concatenate([t, extra.correlation_tau])
        t = np.concatenate([t, extra.tau])
        measured = np.concatenate([measured, extra.variance])
        design = np.vstack([design, extra.design])
        term_edf = np.vstack([term_edf, extra.term_edf])
    active = np.array([name in terms for name in TERMS])
    squared = np.zeros(len(TERMS))
    spread = measured * np.sqrt(2.0 / term_edf[:, TERMS.index("N")])
    for _ in range(iterations):
        whitened = design[:, active] / spread[:, None]
        column_scale = 1.0 / np.linalg.norm(whitened, axis=0)  # terms span many decades
        solution, _ = optimize.nnls(whitened * column_scale, measured / spread)
        squared = np.zeros(len(TERMS))
        squared[active] = solution * column_scale
        parts = _term_spreads(design, squared, term_edf)
        spread = np.maximum(parts.sum(axis=1), 1e-6 * measured)  # EDF below 2e12
    covariance = np.zeros((len(TERMS), len(TERMS)))
    covariance[np.ix_(active, active)] = _sandwich_covariance(
        design[:, active], parts, spread, correlated_tau, joined
    )
    z = norm_ppf(0.5 + level / 2.0)
    slopes = slope_method(sub)
    coefficients: dict[str, Coefficient] = {}
    for k, name in enumerate(TERMS):
        sigma = math.sqrt(max(covariance[k, k], 0.0))
        if not active[k]:
            sigma = math.inf
        c = squared[k]
        upper = c + z * sigma
        lower = c - z * sigma
        slope_value = slopes.get(name)
        if extra is not None and lower <= 0.0 and math.isfinite(upper) and name in RANDOM_TERMS:
            upper = _bound_at_bound(
                k, squared, design, term_edf, spread, level, correlated_tau, joined, active
            )
        if lower > 0.0 and math.isfinite(upper):
            coefficients[name] = Coefficient(
                name, math.sqrt(c), math.sqrt(lower), math.sqrt(upper), True, level, slope_value
            )
        else:
            bound = (
                math.sqrt(upper)
                if math.isfinite(upper)
                else _bound_from_curve(name, design, measured)
            )
            coefficients[name] = Coefficient(name, bound, 0.0, bound, False, level, slope_value)
    return NoiseModel(
        coefficients, squared, covariance, float(t[0]), float(t[-1]), level, result.sample_interval
    )


#: Correlation of overlapping Allan variance estimates at taus a factor r apart, by noise type
#: (order of TERMS): r**-gamma, measured by simulation of each type; white angle noise
#: correlates about 0.5 at any r (every tau reads the same angle samples).
_CORRELATION_GAMMA = (math.nan, 1.0, 0.8, 0.3, 0.3)
_WHITE_ANGLE_CORRELATION = 0.5


def _term_spreads(design: FloatArray, squared: FloatArray, term_edf: FloatArray) -> FloatArray:
    """Standard deviation of each term's share of each Allan variance point, sqrt(2/EDF) A.

    The standard deviation of the whole point is their sum: the variance of an estimate of
    a sum of independent noises is the sum of the parts plus the cross terms 4 A_a A_b / EDF.
    """
    return np.asarray(design * squared * np.sqrt(2.0 / term_edf), dtype=np.float64)


def _covariance_of_points(
    parts: FloatArray, tau: FloatArray, joined: npt.NDArray[np.bool_] | None = None
) -> FloatArray:
    """Model covariance of the Allan variance points from the per-term spreads.

    C_ij = sum_a sum_b u_ia u_jb sqrt(rho_a rho_b), rho_a the correlation of term a across
    taus (_CORRELATION_GAMMA); clipped to the nearest positive semi-definite matrix. Points
    flagged `joined` (another estimator's) are taken as fully correlated with each other.
    """
    distance = np.abs(np.log(tau)[:, None] - np.log(tau)[None, :])
    if joined is not None:
        distance[np.ix_(joined, joined)] = 0.0
    root = np.empty((len(TERMS), tau.size, tau.size))
    for k in range(len(TERMS)):
        if k == 0:
            rho = np.where(distance > 0, _WHITE_ANGLE_CORRELATION, 1.0)
        else:
            rho = np.exp(-_CORRELATION_GAMMA[k] * distance)
        root[k] = np.sqrt(rho)
    mixed = np.einsum("ia,aij->ij", parts, root)
    covariance = mixed * mixed.T
    values, vectors = np.linalg.eigh(covariance)
    return np.asarray((vectors * np.maximum(values, 0.0)) @ vectors.T, dtype=np.float64)


def _sandwich_covariance(
    design: FloatArray,
    parts: FloatArray,
    spread: FloatArray,
    tau: FloatArray,
    joined: npt.NDArray[np.bool_] | None = None,
) -> FloatArray:
    """Covariance of the weighted least-squares solution when the points are correlated.

    H G^T R G H with G the design whitened by each point's standard deviation, H = (G^T G)^-1
    and R the model correlation of the points; the weights ignore the correlation, the
    covariance does not. Columns are scaled to unit norm first: the terms differ by many
    decades and an unscaled inverse would lose the weakly determined ones.
    """
    whitened = design / spread[:, None]
    scale = 1.0 / np.linalg.norm(whitened, axis=0)
    scaled = whitened * scale
    correlation = _covariance_of_points(parts, tau, joined) / np.outer(spread, spread)
    bread = np.linalg.inv(scaled.T @ scaled)
    covariance = bread @ (scaled.T @ correlation @ scaled) @ bread
    return np.asarray(covariance * scale[:, None] * scale[None, :], dtype=np.float64)


def _bound_at_bound(
    k: int,
    squared: FloatArray,
    full_design: FloatArray,
    term_edf: FloatArray,
    spread: FloatArray,
    level: float,
    tau: FloatArray,
    joined: npt.NDArray[np.bool_] | None,
    active: npt.NDArray[np.bool_],
) -> float:
    """Upper bound of a term the fit cannot show, with its own spread taken at the bound.

    The spread of each point is modelled from the fitted terms, so a term fitted near zero
    gets no spread of its own and the bound c + z sigma is too tight where that term carries
    the long taus (the truth then lies above it more often than the level says). The
    standard deviation of the term's estimate is sigma0 (the other terms' noise, the term at
    zero) plus alpha u at a true value u (its own share, relative spread alpha, as a
    chi-square of 2 / alpha**2 degrees); the bound is the u that the fitted c reaches at the
    one-sided level: (c + z sigma0) nu / chi2_nu(tail), which is c + z sigma when alpha is
    small and stays finite when it is not (a Gaussian fixed point would not).
    """
    position = int(np.count_nonzero(active[:k]))

    def sigma(value: float) -> float:
        trial = squared.copy()
        trial[k] = value
        parts = _term_spreads(full_design, trial, term_edf)
        covariance = _sandwich_covariance(full_design[:, active], parts, spread, tau, joined)
        return math.sqrt(max(float(covariance[position, position]), 0.0))

    c = float(squared[k])
    tail = 0.5 - level / 2.0
    z = norm_ppf(1.0 - tail)
    base = sigma(0.0)
    scale = max(c + z * sigma(c), base, 1e-300) * 10.0
    alpha = (sigma(2.0 * scale) - sigma(scale)) / scale
    if alpha <= 0.0:
        return c + z * base
    nu = 2.0 / alpha**2
    return float((c + z * base) * nu / chi2_ppf(tail, nu))


def _bound_from_curve(name: str, design: FloatArray, variance: FloatArray) -> float:
    """A term left out of the model cannot exceed what the whole curve allows."""
    k = TERMS.index(name)
    return float(np.sqrt(np.min(variance / design[:, k])))


def _subset(result: AllanDeviation, keep: npt.NDArray[np.bool_]) -> AllanDeviation:
    return AllanDeviation(
        variant=result.variant,
        tau=result.tau[keep],
        factor=result.factor[keep],
        deviation=result.deviation[keep],
        terms=result.terms[keep],
        sample_interval=result.sample_interval,
        n_phase=result.n_phase,
    )


def slope_method(result: AllanDeviation, *, tolerance: float = 0.1) -> dict[str, float]:
    """IEEE 952 read-off: each term where the local log-log slope is within `tolerance` of its own.

    N is read as ADEV(tau) sqrt(tau) on the -1/2 region (the value at tau = 1 s), Q as
    ADEV tau / sqrt(3) on the -1 region, K as ADEV sqrt(3 / tau) on the +1/2 region, R as
    ADEV sqrt(2) / tau on the +1 region (each the geometric mean over its region), B as the
    flat minimum / 0.664.
    """
    if result.tau.size < 3:
        return {}
    log_tau = np.log(result.tau)
    log_dev = np.log(result.deviation)
    local = np.gradient(log_dev, log_tau)
    readings: dict[str, float] = {}
    k_of = {name: TERMS.index(name) for name in TERMS}
    for name, slope in SLOPES.items():
        region = np.abs(local - slope) < tolerance
        if not np.any(region):
            continue
        if name == "B":
            readings[name] = float(np.min(result.deviation[region]) / FLICKER_FLOOR)
            continue
        unit_dev = np.sqrt(basis(result.tau[region])[:, k_of[name]])
        readings[name] = float(np.exp(np.mean(log_dev[region] - np.log(unit_dev))))
    return readings


# --- templates and integrated noise ---------------------------------------------------------


class Verdict(StrEnum):
    """Outcome of one template point at the spec's confidence level."""

    PASS = "pass"
    """The whole confidence interval lies below the template."""
    FAIL = "fail"
    """The whole confidence interval lies above the template."""
    INCONCLUSIVE = "inconclusive"
    """The interval straddles the template: the record is too short to decide."""


@dataclass(frozen=True)
class TemplateCheck:
    """A template checked point by point; `margin` is measured / template."""

    x: FloatArray
    measured: FloatArray
    limit: FloatArray
    low: FloatArray
    high: FloatArray
    verdicts: list[Verdict]
    level: float
    edf: FloatArray | None = None
    """Degrees of freedom of each point's chi-square interval, where the check knows them."""
    point_level: float | None = None
    """Level of each point's interval when `level` is the joint level of all of them."""

    @property
    def verdict(self) -> Verdict:
        if Verdict.FAIL in self.verdicts:
            return Verdict.FAIL
        if Verdict.INCONCLUSIVE in self.verdicts:
            return Verdict.INCONCLUSIVE
        return Verdict.PASS

    @property
    def margin(self) -> FloatArray:
        return np.asarray(self.measured / self.limit, dtype=np.float64)


def loglog_interpolate(x_points: FloatArray, y_points: FloatArray, x: FloatArray) -> FloatArray:
    """Straight lines between template points on log-log axes; NaN outside the template."""
    xp = np.log(np.asarray(x_points, dtype=np.float64))
    yp = np.log(np.asarray(y_points, dtype=np.float64))
    if np.any(np.diff(xp) <= 0):
        raise AnalysisError(
            "template points are not in increasing order", hint="sort them by tau or f"
        )
    values = np.exp(np.interp(np.log(x), xp, yp))
    outside = (np.log(x) < xp[0] - 1e-12) | (np.log(x) > xp[-1] + 1e-12)
    return np.asarray(np.where(outside, np.nan, values), dtype=np.float64)


def _verdicts(low: FloatArray, high: FloatArray, limit: FloatArray) -> list[Verdict]:
    return [
        Verdict.PASS if h <= lim else Verdict.FAIL if lo > lim else Verdict.INCONCLUSIVE
        for lo, h, lim in zip(low, high, limit, strict=True)
    ]


def check_adev_template(
    result: AllanDeviation,
    band: ConfidenceBand,
    template_tau: FloatArray,
    template_adev: FloatArray,
) -> TemplateCheck:
    """Check every measured tau inside the template's range against its interpolated limit."""
    limit = loglog_interpolate(template_tau, template_adev, result.tau)
    inside = np.isfinite(limit)
    if not np.any(inside):
        raise AnalysisError(
            "no measured tau lies inside the ADEV template",
            hint=f"the curve spans {result.tau[0]:g}..{result.tau[-1]:g} s",
        )
    return TemplateCheck(
        result.tau[inside],
        result.deviation[inside],
        limit[inside],
        band.low[inside],
        band.high[inside],
        _verdicts(band.low[inside], band.high[inside], limit[inside]),
        band.level,
    )


def check_psd_template(
    result: RatePsd,
    template_f: FloatArray,
    template_psd: FloatArray,
    level: float = 0.683,
    *,
    bands_per_decade: int | None = 10,
    joint: bool = True,
) -> TemplateCheck:
    """Check a one-sided PSD against a template (5.4.3.2a.1) in log-spaced bands, jointly.

    A Welch PSD has thousands of bins; the largest of their lower bounds reads noise peaks,
    not the PSD. So the bins inside the template are averaged into `bands_per_decade` bands
    per decade (`None`: every bin on its own), the band's EDF counting the correlation of
    neighbouring Hann bins (`psd.band_edf`), and the band mean is compared with the mean of
    the template over the same bins. With `joint` the chi-square intervals are widened by
    Sidak, level**(1 / bands) each, so that all of them hold together with `level`
    (5.4.3.1a): a FAIL then means the PSD exceeds the template somewhere with that
    confidence for the whole curve, a PASS that it lies under it everywhere.
    """
    from ecssgyro.analysis.psd import band_edf, log_bands  # scipy.signal

    if result.two_sided:
        raise AnalysisError(
            "the PSD template of 5.4.3.2a.1 is one-sided", hint="use a one-sided PSD"
        )
    positive = result.frequency > 0
    f = result.frequency[positive]
    limit = loglog_interpolate(template_f, template_psd, f)
    inside = np.isfinite(limit)
    if not np.any(inside):
        raise AnalysisError("no PSD frequency lies inside the template")
    f, psd, limit = f[inside], result.psd[positive][inside], limit[inside]
    if bands_per_decade is None:
        edges = np.arange(f.size + 1, dtype=np.int64)
    else:
        edges = log_bands(f, bands_per_decade)
    starts, counts = edges[:-1], np.diff(edges)
    centre = np.exp(np.add.reduceat(np.log(f), starts) / counts)
    measured = np.add.reduceat(psd, starts) / counts
    band_limit = np.add.reduceat(limit, starts) / counts
    edf = band_edf(result, counts)
    point_level = level ** (1.0 / counts.size) if joint else level
    low, high = chi_square_interval(measured, edf, point_level)
    return TemplateCheck(
        centre,
        measured,
        band_limit,
        low,
        high,
        _verdicts(low, high, band_limit),
        level,
        edf=edf,
        point_level=point_level,
    )


def integrated_angle_noise(rate: FloatArray, sample_interval: float, period: float) -> float:
    """Standard deviation of the angle accumulated over consecutive periods, rad (5.4.3.2b n.3).

    The mean rate of the whole record (the bias) is removed first; the record is cut into
    whole periods and the angle of each is its summed rate times dt. For pure ARW this is
    N sqrt(period).
    """
    m = max(1, round(period / sample_interval))
    count = rate.shape[0] // m
    if m < 1 or count < 2:
        raise AnalysisError(
            f"a period of {period:g} s needs a record of at least two periods",
            hint="shorten the period or use a longer record",
        )
    mean = float(np.mean(rate))
    angles = np.add.reduceat(
        np.asarray(rate[: count * m], dtype=np.float64), np.arange(0, count * m, m)
    )
    angles = (angles - mean * m) * sample_interval
    return float(np.sqrt(np.mean(angles**2)))
