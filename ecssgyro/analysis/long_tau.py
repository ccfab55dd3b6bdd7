"""Rate random walk K and rate ramp R past the Allan curve: the noise fit extended by Theo1.

K and R show only at the longest taus, where the overlapping Allan deviation (to T/9 by
default) has few degrees of freedom left. Theo1 reads the same record to 0.75 T; its points
beyond the Allan curve are appended to the fit with their exact expected value per term
(`total_deviation.theo1_unit_variance`) and the Howe-Peppler EDF, so K and R are fitted on
about twice to four times the reach. Points whose EDF would fall below one for some term
(random-walk rate noise past about 0.4 T: the EDF formula turns negative) are left out.

The extension is used only when the Allan fit leaves K or R unobservable: where the Allan
curve decides, its results stand as they are (`LONG_TAU_TERMS` say which terms the extended
fit may decide).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ecssgyro.analysis.allan import ALPHA_OF_TERM, AllanDeviation, ConfidenceBand
from ecssgyro.analysis.noise_fit import TERMS, ExtraPoints, NoiseModel, basis, fit_noise_model
from ecssgyro.analysis.total_deviation import (
    LongTauDeviation,
    confidence_interval,
    decimation_for,
    theo1_deviation,
    theo1_edf,
    theo1_factors,
    theo1_unit_variance,
)
from ecssgyro.core.arrays import FloatArray

#: The terms the extended fit decides when the Allan fit cannot show them.
LONG_TAU_TERMS = ("K", "R")
#: Theo1 factors per octave past the Allan curve (the dense Allan grid has about three).
PER_OCTAVE = 3
#: Name of the estimator that decided a term, as the results say it.
ESTIMATOR = "oadev+theo1"


@dataclass(frozen=True)
class LongTauFit:
    """The Theo1 points past the Allan curve, their band, and the fit that used them."""

    theo1: LongTauDeviation
    band: ConfidenceBand
    model: NoiseModel
    estimator: str = ESTIMATOR


def needs_long_tau(model: NoiseModel) -> bool:
    """Whether the Allan fit leaves a long-tau term unobservable."""
    return any(not model.coefficients[name].observable for name in LONG_TAU_TERMS)


def coarse_angle(angle: FloatArray) -> tuple[FloatArray, int]:
    """Every d-th angle point (a copy small enough for Theo1) and d."""
    decimation = decimation_for(int(np.asarray(angle).shape[0]))
    return np.ascontiguousarray(angle[::decimation], dtype=np.float64), decimation


def theo1_points(theo1: LongTauDeviation) -> ExtraPoints:
    """The fit's view of Theo1 points: expected value and EDF of each term at each factor."""
    step = theo1.sample_interval * theo1.decimation
    avar_tau = np.asarray(theo1.factor * step, dtype=np.float64)
    unit = basis(avar_tau)
    design = np.array(
        [
            [
                theo1_unit_variance(int(m), name, float(t), float(unit[i, k]))
                for k, name in enumerate(TERMS)
            ]
            for i, (m, t) in enumerate(zip(theo1.factor, avar_tau, strict=True))
        ],
        dtype=np.float64,
    )
    term_edf = np.array(
        [
            [theo1_edf(ALPHA_OF_TERM[name], theo1.n_phase, int(m)) for name in TERMS]
            for m in theo1.factor
        ],
        dtype=np.float64,
    )
    # Theo1 at tau moves with the overlapping Allan variance at 0.75 tau (measured by
    # simulation of random-walk rate noise: correlation 1.00 there)
    return ExtraPoints("theo1", theo1.tau, theo1.variance, design, term_edf, 0.75 * theo1.tau)


def extend_fit(
    coarse: FloatArray,
    decimation: int,
    sample_interval: float,
    adev: AllanDeviation,
    model: NoiseModel,
    level: float,
) -> LongTauFit | None:
    """Refit the model on the Allan curve and the Theo1 points past its end.

    `coarse` is the angle read every `decimation` samples (`coarse_angle`). None when no
    Theo1 point past the curve has at least one degree of freedom for every term.
    """
    n = int(coarse.shape[0])
    step = sample_interval * decimation
    if n < 12:
        return None
    factors = theo1_factors(n, per_octave=PER_OCTAVE)
    factors = factors[0.75 * factors * step > adev.tau[-1] * (1 + 1e-9)]
    usable = [
        int(m)
        for m in factors
        if min(theo1_edf(ALPHA_OF_TERM[name], n, int(m)) for name in TERMS) >= 1.0
    ]
    if not usable:
        return None
    theo1 = dataclasses.replace(
        theo1_deviation(coarse, step, usable),
        sample_interval=sample_interval,
        decimation=decimation,
    )
    extended = fit_noise_model(adev, tau_min=model.tau_min, level=level, extra=theo1_points(theo1))
    band = confidence_interval(theo1, extended.dominant_alpha(theo1.tau), level)
    return LongTauFit(theo1, band, extended)
