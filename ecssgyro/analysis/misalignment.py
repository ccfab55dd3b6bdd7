"""Misalignment estimators of clause 5.4.5.3, from motion-table runs.

Single axis (5.4.5.3 note 1): the sensing axis is mounted perpendicular to the table axis,
once with the table axis along X_SRF and once along Y_SRF. Turning the table at rate w then
shows the gyro only the small projection p = s . k of its true sensing axis s on the table
axis k, so the slope of output against table rate gives p. The two projections are the
angular misalignments and their root-sum-square the half-cone value (3.2.27 note 3, 5.4.5.1b).
Runs cover whole revolutions so the Earth rate on the perpendicular axes averages out; the
`earth_rate` of each run is then the Earth rate along the table axis.

Multiple axes (4.6.1a-b): from positions that apply known rate vectors in the reference
frame, each axis output is fitted as g . omega + c; the directions g/|g| are the sensing axes,
and their pseudo-inverse is the transformation matrix from axis rates to the reference frame.
Angles in rad.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ecssgyro.analysis.common import (
    Sensitivity,
    Spread,
    as_array,
    least_squares,
    line_fit,
    regress_sensitivity,
    spread_of,
)
from ecssgyro.analysis.scale_factor import RateRun, RunMean, run_mean
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError


@dataclass(frozen=True)
class AxisProjection:
    """Angular projection of the true sensing axis on the table axis (rad)."""

    estimate: float
    uncertainty: float
    applied_rates: FloatArray
    measured_rates: FloatArray
    scale_factor: float
    bias: float | None


def axis_projection(
    runs: Sequence[RateRun] | Sequence[RunMean],
    *,
    scale_factor: float = 1.0,
    bias: float | None = None,
    whole_revolutions: bool = True,
) -> AxisProjection:
    """Projection from runs with the sensing axis perpendicular to the table axis.

    Two distinct table rates (ideally opposite) cancel the bias; with one rate the bias
    must be known from a prior estimate (5.4.5.3b).
    """
    means = [
        r if isinstance(r, RunMean) else run_mean(r, whole_revolutions=whole_revolutions)
        for r in runs
    ]
    if not means:
        raise AnalysisError("no run given for this orientation")
    applied = np.array([m.applied_rate for m in means])
    measured = np.array([m.measured_rate for m in means])
    sigma = np.array([m.uncertainty for m in means])
    if float(np.ptp(applied)) > 0:
        fit = line_fit(applied, measured, sigma, what="the misalignment projection")
        sine, sine_sigma = fit.slope * scale_factor, fit.slope_uncertainty * abs(scale_factor)
    elif bias is not None and applied[0] != 0:
        sine = float(np.mean((scale_factor * measured - bias) / applied))
        sine_sigma = abs(scale_factor) * float(np.sqrt(np.sum(sigma**2))) / len(sigma)
        sine_sigma /= abs(float(applied[0]))
    else:
        raise AnalysisError(
            "the misalignment needs two distinct table rates, or one rate and a known bias",
            hint="the test must contain runs at opposite table rates for each orientation",
        )
    if abs(sine) >= 1:
        raise AnalysisError(
            f"the projection {sine:.3g} is not a small angle",
            hint="mount the sensing axis perpendicular to the table axis (5.4.5.3 note 1)",
        )
    return AxisProjection(
        estimate=math.asin(sine),
        uncertainty=sine_sigma / math.sqrt(1 - sine**2),
        applied_rates=applied,
        measured_rates=measured,
        scale_factor=scale_factor,
        bias=bias,
    )


@dataclass(frozen=True)
class Misalignment:
    """Sensing axis misalignment: projections on X_SRF and Y_SRF and the half-cone value."""

    projection_x: AxisProjection
    projection_y: AxisProjection
    half_cone: float
    half_cone_uncertainty: float

    @property
    def estimate(self) -> float:
        return self.half_cone

    @property
    def uncertainty(self) -> float:
        return self.half_cone_uncertainty


def _half_cone(x: float, y: float, ux: float, uy: float) -> tuple[float, float]:
    cone = math.hypot(x, y)
    if cone == 0.0:
        return 0.0, math.hypot(ux, uy)
    return cone, math.hypot(x * ux, y * uy) / cone


def misalignment(
    x_runs: Sequence[RateRun] | Sequence[RunMean],
    y_runs: Sequence[RateRun] | Sequence[RunMean],
    *,
    scale_factor: float = 1.0,
    bias: float | None = None,
    whole_revolutions: bool = True,
) -> Misalignment:
    """Half-cone misalignment from both perpendicular orientations (5.4.5.3, 3.2.27 note 3)."""
    if not x_runs or not y_runs:
        missing = "X_SRF" if not x_runs else "Y_SRF"
        raise AnalysisError(
            f"no run with the table axis along {missing}",
            hint="the test must contain both perpendicular orientations (5.4.5.3 note 1)",
        )
    px, py = (
        axis_projection(
            runs, scale_factor=scale_factor, bias=bias, whole_revolutions=whole_revolutions
        )
        for runs in (x_runs, y_runs)
    )
    cone, cone_sigma = _half_cone(px.estimate, py.estimate, px.uncertainty, py.uncertainty)
    return Misalignment(px, py, cone, cone_sigma)


@dataclass(frozen=True)
class Position:
    """One multi-position test: the mean rate vector applied in the reference frame and the
    mean output of every axis with its uncertainty.

    For a rotating position averaged over whole revolutions that vector is (table rate +
    Earth rate along the table axis) times the table axis; for a static position it is the
    Earth rate vector expressed in the reference frame.
    """

    applied_rate: FloatArray
    outputs: FloatArray
    uncertainties: FloatArray | None = None


@dataclass(frozen=True)
class AxisAlignment:
    """Multi-axis alignment from multi-position tests (4.6.1a-b, 5.4.5.2.1).

    `sensing_axes[j]` is the unit sensing axis j in the reference frame; `transformation`
    maps the axis rates (after scale factor and bias) to the reference frame.
    `absolute_errors[j]` is the half-cone angle between axis j and its nominal direction;
    `relative_errors[i, j]` the error of the angle between axes i and j against nominal.
    """

    sensing_axes: npt.NDArray[np.float64]
    transformation: npt.NDArray[np.float64]
    scale_factors: FloatArray
    biases: FloatArray
    absolute_errors: FloatArray
    absolute_uncertainties: FloatArray
    relative_errors: npt.NDArray[np.float64]
    nominal_axes: npt.NDArray[np.float64]


def _angle(a: FloatArray, b: FloatArray) -> float:
    """Angle between two unit vectors, accurate for small angles."""
    return math.atan2(float(np.linalg.norm(np.cross(a, b))), float(a @ b))


def multi_axis_alignment(
    positions: Sequence[Position], nominal_axes: npt.ArrayLike
) -> AxisAlignment:
    """Fit every axis on the positions (4.6.1, 5.4.5.2.1); the rates must span 3-D."""
    nominal = np.asarray(nominal_axes, dtype=np.float64)
    if nominal.ndim != 2 or nominal.shape[1] != 3:
        raise AnalysisError("nominal axes must be an (axes x 3) array of directions")
    nominal = nominal / np.linalg.norm(nominal, axis=1, keepdims=True)
    axes = len(nominal)
    if len(positions) < 4:
        raise AnalysisError(
            f"{len(positions)} positions cannot determine the alignment of a multi-axis unit",
            hint="the test must contain at least four positions whose rates span 3-D,"
            " e.g. table axis along +X, -X, +Y, -Y, +Z, -Z of the reference frame",
        )
    omegas = np.array([as_array(p.applied_rate, "applied_rate") for p in positions])
    outputs = np.array([as_array(p.outputs, "outputs") for p in positions])
    if omegas.shape[1] != 3 or outputs.shape[1] != axes:
        raise AnalysisError(f"each position needs a 3-D rate and {axes} outputs")
    sigmas = np.array(
        [
            np.zeros(axes) if p.uncertainties is None else as_array(p.uncertainties, "u")
            for p in positions
        ]
    )
    if np.linalg.matrix_rank(omegas) < 3:
        raise AnalysisError(
            "the applied rates of the positions lie in a plane",
            hint="the test must contain positions about three non-coplanar table axes",
        )
    design = np.column_stack([omegas, np.ones(len(positions))])
    directions = np.empty((axes, 3))
    scale_factors, biases, sigma_angle = np.empty(axes), np.empty(axes), np.empty(axes)
    for j in range(axes):
        fit = least_squares(design, outputs[:, j], sigmas[:, j])
        gain = fit.parameters[:3]
        norm = float(np.linalg.norm(gain))
        directions[j] = gain / norm
        scale_factors[j] = 1.0 / norm
        biases[j] = fit.parameters[3] / norm
        across = np.eye(3) - np.outer(directions[j], directions[j])
        sigma_angle[j] = (
            math.sqrt(max(np.trace(across @ fit.covariance[:3, :3] @ across), 0)) / norm
        )
    absolute = np.array([_angle(directions[j], nominal[j]) for j in range(axes)])
    relative = np.zeros((axes, axes))
    for i in range(axes):
        for j in range(axes):
            relative[i, j] = _angle(directions[i], directions[j]) - _angle(nominal[i], nominal[j])
    return AxisAlignment(
        sensing_axes=directions,
        transformation=np.asarray(np.linalg.pinv(directions), dtype=np.float64),
        scale_factors=scale_factors,
        biases=biases,
        absolute_errors=absolute,
        absolute_uncertainties=sigma_angle,
        relative_errors=relative,
        nominal_axes=nominal,
    )


@dataclass(frozen=True)
class AlignmentChange:
    """Angle by which the sensing axis moved between two estimates (5.4.5.3c)."""

    estimate: float
    uncertainty: float
    before: Misalignment
    after: Misalignment


def alignment_change(before: Misalignment, after: Misalignment) -> AlignmentChange:
    """Repeatability before/after an environment: the angular move of the axis (5.4.5.3c)."""
    dx = after.projection_x.estimate - before.projection_x.estimate
    dy = after.projection_y.estimate - before.projection_y.estimate
    ux = math.hypot(after.projection_x.uncertainty, before.projection_x.uncertainty)
    uy = math.hypot(after.projection_y.uncertainty, before.projection_y.uncertainty)
    change, sigma = _half_cone(dx, dy, ux, uy)
    return AlignmentChange(change, sigma, before, after)


@dataclass(frozen=True)
class AlignmentSpread:
    """Stability or repeatability from a set of estimates (5.4.5.3c-d).

    `estimate` is the largest angle between one estimate and the mean axis direction;
    `x` and `y` give the spread of each projection for other performance types.
    """

    kind: str
    estimate: float
    uncertainty: float
    x: Spread
    y: Spread


def alignment_spread(
    estimates: Sequence[Misalignment], *, kind: str = "stability"
) -> AlignmentSpread:
    """Spread of periodic or repeated misalignment estimates (5.4.5.3c-d)."""
    what = f"alignment {kind}"
    x = spread_of(
        [m.projection_x.estimate for m in estimates],
        [m.projection_x.uncertainty for m in estimates],
        what=what,
    )
    y = spread_of(
        [m.projection_y.estimate for m in estimates],
        [m.projection_y.uncertainty for m in estimates],
        what=what,
    )
    departures = np.hypot(x.estimates - x.mean, y.estimates - y.mean)
    worst = int(np.argmax(departures))
    return AlignmentSpread(
        kind=kind,
        estimate=float(departures[worst]),
        uncertainty=math.hypot(float(x.uncertainties[worst]), float(y.uncertainties[worst])),
        x=x,
        y=y,
    )


@dataclass(frozen=True)
class AlignmentThermalSensitivity:
    """Projections against temperature (5.4.5.2.5): rad per K for each and combined."""

    estimate: float
    uncertainty: float
    x: Sensitivity
    y: Sensitivity


def alignment_thermal_sensitivity(
    temperatures: npt.ArrayLike, estimates: Sequence[Misalignment]
) -> AlignmentThermalSensitivity:
    """Both projections regressed on temperature, combined by RSS (5.4.5.2.5)."""
    needs = "the test must contain misalignment estimates at two temperatures at least"
    x = regress_sensitivity(
        temperatures,
        [m.projection_x.estimate for m in estimates],
        [m.projection_x.uncertainty for m in estimates],
        quantity="temperature",
        must_contain=needs,
    )
    y = regress_sensitivity(
        temperatures,
        [m.projection_y.estimate for m in estimates],
        [m.projection_y.uncertainty for m in estimates],
        quantity="temperature",
        must_contain=needs,
    )
    combined, sigma = _half_cone(x.estimate, y.estimate, x.uncertainty, y.uncertainty)
    return AlignmentThermalSensitivity(combined, sigma, x, y)
