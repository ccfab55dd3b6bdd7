"""A set of measured values against a limit, the way clause 5.1 and the requirement texts
put it: by performance type, by statistical interpretation, and with the worst-case sensor.

Performance types (5.4.2.2.2 and the like): `max` is the largest magnitude, `1-sigma` the
sample standard deviation, `peak-to-peak` the full excursion, and `68%`, `95%`, `99.7%` a
bound that the magnitude stays under with that probability. For those the Gaussian bound
is |mean| + k s with k = 1, 2, 3, the equivalence the notes of 5.1.1 give; the
distribution-free bound is an order statistic of the magnitudes. With few samples the
empirical quantile is not supported, and the result says which bound was used and why.

Statistical interpretations (ESA pointing handbook, as DESIGN.md sets out): `temporal`
evaluates each sensor over its own time series, `ensemble` each time point across the
sensors, `mixed` pools everything. The worst group decides (5.1.2a: worst-case sensor).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np
import numpy.typing as npt
from scipy import stats

from ecssgyro.core.errors import AnalysisError

PerformanceType = Literal["max", "1-sigma", "68%", "95%", "99.7%", "peak-to-peak"]
Interpretation = Literal["temporal", "ensemble", "mixed"]
BoundMethod = Literal["auto", "gaussian", "distribution-free"]

#: Probability and Gaussian k of the confidence-level performance types (5.1.1 notes).
LEVELS: dict[str, tuple[float, float]] = {
    "68%": (0.68, 1.0),
    "95%": (0.95, 2.0),
    "99.7%": (0.997, 3.0),
}


@dataclass(frozen=True)
class Bound:
    """One performance value and how it was obtained."""

    value: float
    performance_type: str
    method: str
    samples: int
    reason: str = ""


def _check_choice(value: str, allowed: object, what: str) -> None:
    options = get_args(allowed)
    if value not in options:
        raise AnalysisError(f"unknown {what} '{value}'", hint="use one of " + ", ".join(options))


def gaussian_bound(
    values: npt.NDArray[np.float64], level: float, confidence: float | None
) -> tuple[float, float]:
    """|mean| + k s, returned with k. Without a confidence k is 1, 2 or 3 for the named
    levels (5.1.1 notes); with one it is Howe's two-sided tolerance factor on the exact
    normal quantile, which covers the sampling error of mean and s for small n."""
    n = len(values)
    if n < 2:
        raise AnalysisError("a Gaussian bound needs two values at least")
    if confidence is None:
        named = {p: k for p, k in LEVELS.values()}
        k = named.get(level, float(stats.norm.ppf(0.5 + level / 2)))
    else:
        chi2 = float(stats.chi2.ppf(1 - confidence, n - 1))
        k = float(stats.norm.ppf(0.5 + level / 2)) * math.sqrt((n - 1) * (1 + 1 / n) / chi2)
    mean, sigma = float(np.mean(values)), float(np.std(values, ddof=1))
    return abs(mean) + k * sigma, k


def distribution_free_bound(
    values: npt.NDArray[np.float64], level: float, confidence: float | None
) -> tuple[float | None, str]:
    """The magnitude quantile at `level` from order statistics, or None when the sample is
    too small to support it (with the reason)."""
    magnitudes = np.sort(np.abs(values))
    n = len(magnitudes)
    if confidence is None:
        needed = math.ceil(1 / (1 - level))
        if n < needed:
            return None, f"{n} values cannot show a {level:.1%} quantile (needs {needed})"
        return float(np.quantile(magnitudes, level, method="higher")), "empirical quantile"
    # Smallest order r with P(Binomial(n, level) <= r - 1) >= confidence.
    ranks = np.arange(1, n + 1)
    ok = stats.binom.cdf(ranks - 1, n, level) >= confidence
    if not np.any(ok):
        needed = math.ceil(math.log(1 - confidence) / math.log(level))
        return None, (
            f"{n} values cannot bound the {level:.1%} quantile with {confidence:.0%} confidence"
            f" (needs {needed})"
        )
    r = int(ranks[ok][0])
    return float(magnitudes[r - 1]), f"order statistic {r} of {n}"


def performance_value(
    values: Sequence[float] | npt.NDArray[np.float64],
    performance_type: str,
    *,
    method: str = "auto",
    confidence: float | None = None,
) -> Bound:
    """The performance value of one set of values (5.1, 5.4.2.2.2 performance types)."""
    _check_choice(performance_type, PerformanceType, "performance type")
    _check_choice(method, BoundMethod, "bound method")
    data = np.asarray(values, dtype=np.float64)
    if data.ndim != 1 or len(data) == 0 or not np.all(np.isfinite(data)):
        raise AnalysisError("the values must be a non-empty list of finite numbers")
    n = len(data)
    if performance_type == "max":
        return Bound(float(np.max(np.abs(data))), performance_type, "sample maximum", n)
    if performance_type == "peak-to-peak":
        return Bound(float(np.ptp(data)), performance_type, "sample peak to peak", n)
    if performance_type == "1-sigma":
        if n < 2:
            raise AnalysisError("a 1-sigma value needs two values at least")
        return Bound(float(np.std(data, ddof=1)), performance_type, "sample standard deviation", n)
    level, _ = LEVELS[performance_type]
    if method in ("auto", "distribution-free"):
        value, how = distribution_free_bound(data, level, confidence)
        if value is not None:
            return Bound(value, performance_type, f"distribution-free ({how})", n)
        if method == "distribution-free":
            raise AnalysisError(how, hint="add samples or use the Gaussian bound")
        reason = how
    else:
        reason = "Gaussian bound requested"
    bound, k = gaussian_bound(data, level, confidence)
    label = f"Gaussian |mean| + {k:.3g} sigma"
    if confidence is not None:
        label += f" (tolerance factor, {confidence:.0%} confidence)"
    return Bound(bound, performance_type, label, n, reason)


@dataclass(frozen=True)
class Assessment:
    """Values against a limit: the deciding value, the verdict and every group's value."""

    value: float
    limit: float
    compliant: bool
    margin: float
    performance_type: str
    interpretation: str
    worst_group: int
    groups: tuple[Bound, ...]

    @property
    def method(self) -> str:
        return self.groups[self.worst_group].method


def assess(
    values: Sequence[Sequence[float]] | npt.NDArray[np.float64],
    limit: float,
    performance_type: str,
    interpretation: str = "temporal",
    *,
    method: str = "auto",
    confidence: float | None = None,
) -> Assessment:
    """Compare measured values with a limit; `values[s]` is the series of sensor s.

    `temporal`: one value per sensor over its series, the worst sensor decides (5.1.2a).
    `ensemble`: one value per time index across sensors (equal lengths), the worst time
    decides. `mixed`: all values pooled.
    """
    _check_choice(interpretation, Interpretation, "statistical interpretation")
    series = [np.asarray(v, dtype=np.float64).ravel() for v in values]
    if not series or any(len(s) == 0 for s in series):
        raise AnalysisError("every sensor needs at least one value")
    if interpretation == "temporal":
        groups = series
    elif interpretation == "ensemble":
        if len({len(s) for s in series}) > 1:
            raise AnalysisError(
                "an ensemble interpretation needs the same time points for every sensor",
                hint="give each sensor one value per common time point",
            )
        groups = list(np.column_stack(series))
    else:
        groups = [np.concatenate(series)]
    bounds = tuple(
        performance_value(g, performance_type, method=method, confidence=confidence) for g in groups
    )
    worst = int(np.argmax([b.value for b in bounds]))
    value = bounds[worst].value
    return Assessment(
        value=value,
        limit=limit,
        compliant=value <= limit,
        margin=limit - value,
        performance_type=performance_type,
        interpretation=interpretation,
        worst_group=worst,
        groups=bounds,
    )
