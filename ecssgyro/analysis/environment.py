"""Bias sensitivity to an environment applied as a vector (5.4.2.2.6): the magnetic flux
density of a Helmholtz coil, the specific force of static positions.

One bias estimate per applied level (a window of a record) is regressed on the three
components of the applied vector, with a free intercept: b = b0 + k . s. The weights are the
estimates' own 1-sigma uncertainties; a scatter larger than stated inflates the covariance by
the Birge ratio (`common.least_squares`). The sensitivity of one sensing axis is the vector
k; its magnitude |k| is the largest bias change per unit of stimulus in any direction, the
figure a requirement bounds. Its uncertainty is propagated to first order; near |k| = 0 the
magnitude is biased upwards by the noise (its expectation is about the noise of k times
sqrt(3)), which errs on the safe side.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ecssgyro.analysis.common import as_array, least_squares
from ecssgyro.core.errors import AnalysisError

_AXES = "XYZ"


@dataclass(frozen=True)
class VectorSensitivity:
    """b = intercept + sensitivity . applied, from one estimate per applied level."""

    sensitivity: tuple[float, float, float]
    covariance: tuple[tuple[float, float, float], ...]
    """3 x 3 covariance of the sensitivity components."""
    intercept: float
    magnitude: float
    magnitude_uncertainty: float
    largest_applied: float
    """Largest magnitude of the applied vector: the range the test covered."""
    residuals: tuple[float, ...]

    @property
    def uncertainties(self) -> tuple[float, float, float]:
        """1-sigma of each component."""
        c = self.covariance
        return (
            math.sqrt(max(c[0][0], 0.0)),
            math.sqrt(max(c[1][1], 0.0)),
            math.sqrt(max(c[2][2], 0.0)),
        )


def vector_sensitivity(
    applied: npt.ArrayLike,
    estimates: Sequence[float] | npt.ArrayLike,
    uncertainties: Sequence[float] | npt.ArrayLike,
    *,
    quantity: str,
    must_contain: str,
) -> VectorSensitivity:
    """Sensitivity vector of the bias to `quantity`, applied as (n, 3) vectors."""
    s = np.asarray(applied, dtype=np.float64)
    y = as_array(estimates, "estimates")
    sigma = as_array(uncertainties, "uncertainties")
    if s.ndim != 2 or s.shape[1] != 3 or s.shape[0] != y.size or sigma.size != y.size:
        raise AnalysisError(
            f"the {quantity} sensitivity needs one applied vector (3 components) and one "
            "uncertainty per estimate"
        )
    unvaried = [_AXES[i] for i in range(3) if float(np.ptp(s[:, i])) == 0.0]
    if unvaried:
        raise AnalysisError(
            f"the {quantity} was never varied along {', '.join(unvaried)}: the sensitivity "
            "along it is not measured",
            hint=must_contain,
        )
    if y.size < 5:
        raise AnalysisError(
            f"the {quantity} sensitivity needs five estimates at least (three components and "
            f"an intercept, and one to spare), got {y.size}",
            hint=must_contain,
        )
    fit = least_squares(np.column_stack([np.ones(y.size), s]), y, sigma)
    k = fit.parameters[1:]
    covariance = fit.covariance[1:, 1:]
    magnitude = float(np.linalg.norm(k))
    if magnitude > 0.0:
        direction = k / magnitude
        spread = float(direction @ covariance @ direction)
    else:
        spread = float(np.max(np.linalg.eigvalsh(covariance)))
    return VectorSensitivity(
        sensitivity=(float(k[0]), float(k[1]), float(k[2])),
        covariance=tuple((float(row[0]), float(row[1]), float(row[2])) for row in covariance),
        intercept=float(fit.parameters[0]),
        magnitude=magnitude,
        magnitude_uncertainty=math.sqrt(max(spread, 0.0)),
        largest_applied=float(np.max(np.linalg.norm(s, axis=1))),
        residuals=tuple(float(r) for r in fit.residuals),
    )


@dataclass(frozen=True)
class EnvironmentChange:
    """Mean bias with an environment applied less the mean bias without it."""

    change: float
    uncertainty: float
    on: int
    off: int


def bias_change(
    estimates: Sequence[float],
    uncertainties: Sequence[float],
    applied: Sequence[bool],
    *,
    what: str,
) -> EnvironmentChange:
    """The change of the bias under an environment (5.4.2.2.6c): b = b_off + change * on by
    weighted least squares, i.e. the weighted mean of the windows under the environment less
    that of the quiet ones, with the Birge inflation when they scatter more than stated."""
    y = as_array(estimates, "estimates")
    sigma = as_array(uncertainties, "uncertainties")
    on = np.asarray(applied, dtype=bool)
    if y.size != sigma.size or y.size != on.size:
        raise AnalysisError(f"{what}: one uncertainty and one on/off flag per estimate")
    if not on.any() or on.all():
        raise AnalysisError(
            f"{what}: the change needs windows both with and without the environment",
            hint="the test must alternate quiet windows and windows under the environment",
        )
    fit = least_squares(np.column_stack([np.ones(y.size), on.astype(np.float64)]), y, sigma)
    return EnvironmentChange(
        change=float(fit.parameters[1]),
        uncertainty=math.sqrt(max(float(fit.covariance[1, 1]), 0.0)),
        on=int(on.sum()),
        off=int((~on).sum()),
    )
