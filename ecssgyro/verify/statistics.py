"""The statistical contract of a verdict (docs/statistics.md), implemented once.

A requirement names a performance type (5.4.2.2.2 and the like: `max`, `1-sigma`, `68%`,
`95%`, `99.7%`, `peak-to-peak`), a statistical interpretation (`temporal`, `ensemble`,
`mixed`) and a confidence level gamma (5.1.1). From the values a procedure found per unit,
each with its standard measurement uncertainty, this module forms, for every group the
interpretation defines, one **value** (the estimate) and one **bound**: a one-sided
confidence bound at gamma on the population's value, so that a population which exactly
meets the limit is found compliant in at most 1 - gamma of the campaigns that could have
been run. The verdict follows from both (`verdict`): non-compliant when the value does not
meet the limit, compliant when the bound meets it, partially compliant in between, and not
verified when no bound at gamma can be formed from the sample.

Bounds per performance type (n values in a group):
- `max`: the largest magnitude of the values tested, each widened by z_gamma standard
  uncertainties (or bounded by the interval its analysis computed at gamma);
- `peak-to-peak`: the largest upper bound minus the smallest lower bound;
- `1-sigma`: the chi-square upper bound on the standard deviation, s sqrt((n-1)/chi2);
- `68%`, `95%`, `99.7%` (coverage p of the magnitude): distribution-free when the order
  statistics reach gamma (the largest of n values bounds the p quantile with confidence
  1 - p^n), otherwise the one-sided normal tolerance bound |mean| + k s with
  k = k(n, (1 + p)/2, gamma) from the noncentral t, and the assumption said in words.

Interpretations (ESA pointing handbook): `temporal` evaluates each unit over its own values,
the worst unit deciding (5.1.2a); `ensemble` each observation index across the units;
`mixed` pools everything.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal, get_args

import numpy as np
import numpy.typing as npt

from ecssgyro.core.errors import AnalysisError
from ecssgyro.core.tolerance import (
    COVERAGE,
    DEFAULT_CONFIDENCE,
    LOWEST_CONFIDENCE,
    binomial_cdf,
    check_level,
    distribution_free_size,
    normal_quantile,
    order_statistic,
    percent,
    sigma_factor,
    tolerance_factor,
)

if TYPE_CHECKING:
    from ecssgyro.spec.model import Requirement, Spec

PerformanceType = Literal["max", "1-sigma", "68%", "95%", "99.7%", "peak-to-peak"]
Interpretation = Literal["temporal", "ensemble", "mixed"]
BoundMethod = Literal["auto", "gaussian", "distribution-free"]
Verdict = Literal["compliant", "partially-compliant", "non-compliant", "not-verified"]
FloatArray = npt.NDArray[np.float64]

# --- the confidence level of a requirement -------------------------------------------------


@dataclass(frozen=True)
class Confidence:
    """The confidence level a verdict uses, and where it comes from."""

    level: float
    source: Literal["requirement", "defaults", "assumed"]
    note: str = ""
    """Said in the verdict when the level is not the spec's own (assumed, or raised to 50 %)."""

    @property
    def words(self) -> str:
        return f"{percent(self.level)} confidence"


def confidence_of(spec: Spec, requirement: Requirement) -> Confidence | None:
    """The requirement's confidence level, else the spec default, else the assumed one
    (said so); None while it is TBS."""
    own = requirement.confidence_level
    asked = own if own is not None else spec.defaults.confidence_level
    if asked == "TBS":
        return None
    if not isinstance(asked, float):
        return Confidence(
            DEFAULT_CONFIDENCE,
            "assumed",
            f"the spec states no confidence level (5.1.1): {percent(DEFAULT_CONFIDENCE)} "
            "(1 sigma) assumed",
        )
    source: Literal["requirement", "defaults"] = "requirement" if own is not None else "defaults"
    if asked < LOWEST_CONFIDENCE:
        return Confidence(
            LOWEST_CONFIDENCE,
            source,
            f"a {percent(asked)} level would put the bound below the estimate: "
            f"{percent(LOWEST_CONFIDENCE)} used",
        )
    return Confidence(asked, source)


# --- one group of values -------------------------------------------------------------------


@dataclass(frozen=True)
class Bound:
    """One group's value and its bound at the confidence level, and how they were formed."""

    value: float
    """The estimate: what the values say, with no confidence added."""
    bound: float | None
    """One-sided bound at `confidence` (upper for an upper limit); None when none exists."""
    performance_type: str
    method: str
    """How the bound was formed, in words."""
    samples: int
    assumption: str = ""
    """What the bound assumes, in words ('' when nothing beyond independent values)."""
    reason: str = ""
    """Why no bound could be formed, or why not distribution-free."""


def _check_choice(value: str, allowed: object, what: str) -> None:
    options = get_args(allowed)
    if value not in options:
        raise AnalysisError(f"unknown {what} '{value}'", hint="use one of " + ", ".join(options))


def _as_array(
    values: Sequence[float] | FloatArray | float | None, n: int, fill: float
) -> FloatArray:
    if values is None:
        return np.full(n, fill)
    data = np.asarray(values, dtype=np.float64)
    return np.full(n, float(data)) if data.ndim == 0 else data


def performance_value(
    values: Sequence[float] | FloatArray,
    performance_type: str,
    *,
    confidence: float = DEFAULT_CONFIDENCE,
    uncertainty: Sequence[float] | FloatArray | float | None = None,
    bounds: Sequence[float] | FloatArray | None = None,
    method: str = "auto",
    lower: bool = False,
) -> Bound:
    """The value and the bound at `confidence` of one group of values.

    `uncertainty`: the standard measurement uncertainty of each value (Gaussian); `bounds`:
    where finite, the one-sided bound at `confidence` that a value's own analysis computed
    (it replaces value + z u). `lower`: the limit is a lower one (bandwidth, coverage), so
    the smallest value and lower bounds decide.
    """
    _check_choice(performance_type, PerformanceType, "performance type")
    _check_choice(method, BoundMethod, "bound method")
    data = np.asarray(values, dtype=np.float64)
    if data.ndim != 1 or len(data) == 0 or not np.all(np.isfinite(data)):
        raise AnalysisError("the values must be a non-empty list of finite numbers")
    check_level("confidence", confidence)
    n = len(data)
    sigma = _as_array(uncertainty, n, 0.0)
    own = _as_array(bounds, n, math.nan)
    if lower:
        return _smallest(data, sigma, own, confidence, performance_type)
    if performance_type == "max":
        return _largest(data, sigma, own, confidence)
    if performance_type == "peak-to-peak":
        z = normal_quantile(confidence)
        bound = float(np.max(data + z * sigma) - np.min(data - z * sigma))
        widened = bool(np.any(sigma > 0))
        return Bound(
            float(np.ptp(data)),
            bound,
            performance_type,
            f"peak to peak, each end widened by {z:.3g} standard uncertainties"
            if widened
            else "peak to peak (no measurement uncertainty given: the bound is the value)",
            n,
            "Gaussian measurement errors" if widened else "",
        )
    if performance_type == "1-sigma":
        if n < 2:
            return Bound(
                0.0,
                None,
                performance_type,
                "sample standard deviation",
                n,
                reason="one value shows no spread",
            )
        s = float(np.std(data, ddof=1))
        factor = sigma_factor(n, confidence)
        return Bound(
            s,
            s * factor,
            performance_type,
            f"sample standard deviation x {factor:.3g} (chi-square upper bound, {n - 1} "
            "degrees of freedom)",
            n,
            "normally distributed values",
        )
    return _quantile(data, COVERAGE[performance_type], performance_type, confidence, method)


def _largest(data: FloatArray, sigma: FloatArray, own: FloatArray, confidence: float) -> Bound:
    magnitudes = np.abs(data)
    z = normal_quantile(confidence)
    computed = np.isfinite(own)
    upper = np.where(computed, own, magnitudes + z * sigma)
    if np.any(computed):
        how = f"largest value; bounds from the analyses' intervals at {percent(confidence)}"
        assumption = ""
    elif np.any(sigma > 0) and z > 0:
        how = f"largest value plus {z:.3g} standard uncertainties"
        assumption = "Gaussian measurement errors"
    elif np.any(sigma > 0):
        how = f"largest value (at {percent(confidence)} the bound is the value itself)"
        assumption = ""
    else:
        how = "largest value (no measurement uncertainty given: the bound is the value)"
        assumption = ""
    return Bound(
        float(np.max(magnitudes)),
        float(np.max(upper)),
        "max",
        how,
        len(data),
        assumption,
    )


def _smallest(
    data: FloatArray, sigma: FloatArray, own: FloatArray, confidence: float, kind: str
) -> Bound:
    z = normal_quantile(confidence)
    computed = np.isfinite(own)
    lowest = np.where(computed, own, data - z * sigma)
    widened = bool(np.any(sigma > 0) or np.any(computed))
    return Bound(
        float(np.min(data)),
        float(np.min(lowest)),
        kind,
        ("smallest value less its uncertainty at " + percent(confidence))
        if widened
        else "smallest value (no measurement uncertainty given: the bound is the value)",
        len(data),
        "Gaussian measurement errors" if np.any(sigma > 0) and not np.all(computed) else "",
    )


def _quantile(data: FloatArray, p: float, kind: str, confidence: float, method: str) -> Bound:
    """The p quantile of the magnitude: order statistics, else the normal tolerance bound."""
    n = len(data)
    magnitudes = np.sort(np.abs(data))
    needed = distribution_free_size(p, confidence)
    rank = order_statistic(n, p, confidence) if method != "gaussian" else None
    if rank is not None:
        middle = order_statistic(n, p, 0.5) or rank
        reached = binomial_cdf(rank - 1, n, p)
        return Bound(
            float(magnitudes[middle - 1]),
            float(magnitudes[rank - 1]),
            kind,
            f"distribution-free: magnitude {rank} of {n} in increasing order bounds the "
            f"{percent(p)} quantile with {percent(reached)} confidence",
            n,
        )
    short = (
        f"{n} values cannot bound the {percent(p)} quantile distribution-free at "
        f"{percent(confidence)} (that needs {needed})"
    )
    if method == "distribution-free":
        raise AnalysisError(short, hint="add values, or use the normal tolerance bound")
    if n < 2:
        return Bound(
            float(magnitudes[0]),
            None,
            kind,
            "normal tolerance bound",
            n,
            reason=f"{short}, and one value shows no spread for a normal bound",
        )
    tail = 0.5 * (1.0 + p)
    mean, s = abs(float(np.mean(data))), float(np.std(data, ddof=1))
    k = tolerance_factor(n, tail, confidence)
    return Bound(
        mean + normal_quantile(tail) * s,
        mean + k * s,
        kind,
        f"normal tolerance bound |mean| + k s, k({n}, {percent(tail)}, "
        f"{percent(confidence)}) = {k:.4g}",
        n,
        f"normally distributed values (a distribution-free bound needs {needed})",
        short if method == "auto" else "normal bound requested",
    )


# --- the groups of an interpretation, and the verdict --------------------------------------


@dataclass(frozen=True)
class Assessment:
    """Every group's value and bound; the worst group decides (5.1.2a)."""

    performance_type: str
    interpretation: str
    confidence: float
    groups: tuple[Bound, ...]
    lower: bool = False

    def _badness(self, bound: Bound, failing: bool) -> float:
        """How far on the wrong side a group is: its value when it fails, else its bound."""
        if failing:
            reach = bound.value
        else:
            reach = (-math.inf if self.lower else math.inf) if bound.bound is None else bound.bound
        return -reach if self.lower else reach

    @property
    def worst_group(self) -> int:
        """The group whose bound is furthest on the wrong side of any limit."""
        keys = [self._badness(g, False) for g in self.groups]
        return max(range(len(keys)), key=keys.__getitem__)

    @property
    def value(self) -> float:
        """The worst value of all groups."""
        values = [g.value for g in self.groups]
        return min(values) if self.lower else max(values)

    def decide(
        self, limit: float, *, offset: float = 0.0, settled: bool = True
    ) -> tuple[int, Verdict]:
        """The deciding group and its verdict: the worst verdict of all groups (5.1.2a), and
        among equals the group furthest on the wrong side. `offset` is added to every value
        and bound (declared EOL allowances)."""
        verdicts = [
            verdict(
                g.value + offset,
                None if g.bound is None else g.bound + offset,
                limit,
                lower=self.lower,
                settled=settled,
            )
            for g in self.groups
        ]
        keys = [
            (-_RANK[v], self._badness(g, v == "non-compliant"))
            for v, g in zip(verdicts, self.groups, strict=True)
        ]
        index = max(range(len(keys)), key=keys.__getitem__)
        return index, verdicts[index]


#: Worst first, as the results order them (VERDICT_ORDER).
_RANK: dict[str, int] = {
    "non-compliant": 0,
    "not-verified": 1,
    "partially-compliant": 2,
    "compliant": 3,
}


def assess(
    values: Sequence[Sequence[float] | FloatArray] | FloatArray,
    performance_type: str,
    interpretation: str = "temporal",
    *,
    confidence: float = DEFAULT_CONFIDENCE,
    uncertainty: Sequence[float] | None = None,
    bounds: Sequence[float | None] | None = None,
    method: str = "auto",
    lower: bool = False,
) -> Assessment:
    """Group the values of each unit (`values[s]` is the series of unit s, `uncertainty[s]`
    the standard uncertainty of its values, `bounds[s]` a bound at `confidence` its analysis
    computed for its worst value) as the interpretation says, and bound every group.

    `temporal`: one group per unit over its series, the worst unit decides (5.1.2a).
    `ensemble`: one group per observation index across the units (equal lengths), the worst
    index decides. `mixed`: all values pooled.
    """
    _check_choice(interpretation, Interpretation, "statistical interpretation")
    series = [np.asarray(v, dtype=np.float64).ravel() for v in values]
    if not series or any(len(s) == 0 for s in series):
        raise AnalysisError("every unit needs at least one value")
    sigmas = [
        np.full(len(s), 0.0 if uncertainty is None else uncertainty[i])
        for i, s in enumerate(series)
    ]
    owns = [
        np.full(len(s), _or_nan(None if bounds is None else bounds[i]))
        for i, s in enumerate(series)
    ]
    if interpretation == "temporal":
        groups = list(zip(series, sigmas, owns, strict=True))
    elif interpretation == "ensemble":
        if len({len(s) for s in series}) > 1:
            raise AnalysisError(
                "an ensemble interpretation needs the same observations for every unit",
                hint="give each unit one value per common observation",
            )
        groups = [
            (np.column_stack(series)[i], np.column_stack(sigmas)[i], np.column_stack(owns)[i])
            for i in range(len(series[0]))
        ]
    else:
        groups = [(np.concatenate(series), np.concatenate(sigmas), np.concatenate(owns))]
    found = tuple(
        performance_value(
            data,
            performance_type,
            confidence=confidence,
            uncertainty=sigma,
            bounds=own,
            method=method,
            lower=lower,
        )
        for data, sigma, own in groups
    )
    return Assessment(performance_type, interpretation, confidence, found, lower)


def _or_nan(value: float | None) -> float:
    return math.nan if value is None else float(value)


def verdict(
    value: float, bound: float | None, limit: float, *, lower: bool = False, settled: bool = True
) -> Verdict:
    """Non-compliant when the value does not meet the limit; compliant when its bound at the
    confidence level meets it too (and the procedure says the test settles it); partially
    compliant when the bound does not; not verified when there is no bound at the level."""
    meets = value >= limit if lower else value <= limit
    if not meets:
        return "non-compliant"
    if bound is None:
        return "not-verified"
    bound_meets = bound >= limit if lower else bound <= limit
    return "compliant" if bound_meets and settled else "partially-compliant"
