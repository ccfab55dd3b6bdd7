"""Misalignment procedures (5.4.5.3): motion-table runs with the sensing axis across the table.

Each record of one mounting, the sensing axis perpendicular to the table axis and runs at
opposite table rates over whole revolutions, gives the projection p = s . k of the true
sensing axis s on the table axis k (the slope of output against table rate: bias, Earth
rate and scale factor drop to second order, note 1). With the table axis expressed in the
unit's reference frame (the campaign's `orientation.frame`), two mountings whose table axes
span the plane across the nominal axis n give the misalignment vector m in that plane, by
weighted least squares on p_i = m . k_i. Its norm is the half-cone value (5.4.5.1b); the
estimated axis is n sqrt(1 - |m|^2) + m, and the relative error of two axes is the angle
between their estimated axes minus the nominal angle (5.4.5.2.1b).

"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import partial

import numpy as np
import numpy.typing as npt

from ecssgyro.analysis.earth import earth_rate_on_axis
from ecssgyro.analysis.misalignment import axis_projection
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.spec.model import Requirement
from ecssgyro.verify.analyses.scale_factor import RateRuns
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.plot_data import AxisDirection, MisalignmentPlot
from ecssgyro.verify.procedures.base import (
    ENVIRONMENT_WORDS,
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    article,
    confidence_level,
    turns_whole_revolutions,
    usable,
)
from ecssgyro.verify.tasks import RecordTask

Vector = npt.NDArray[np.float64]

#: Largest angle between sensing and table axes still called perpendicular (note 1).
_PERPENDICULAR_TOLERANCE = math.sin(math.radians(1.0))

_MOTION_ROLES = ("motion-table", "multi-position", "environment")


@dataclass(frozen=True)
class _Mounting:
    """One record's mounting: table axis and nominal sensing axis in the unit frame."""

    table_axis: Vector
    nominal_axis: Vector


def mounting_of(record: CampaignRecord) -> _Mounting | None:
    """The mounting of a record turning about one fixed table axis, or None.

    None when the campaign does not give the unit frame, when segments change the mounting,
    or when the record has no turning segment.
    """
    frame = record.orientation.frame
    if frame is None:
        return None
    turning = [s for s in record.segments if s.rates]
    if not turning:
        return None
    first = turning[0]
    for segment in turning:
        same_frame = segment.frame is None or np.allclose(segment.frame, frame, atol=1e-9)
        same_table = segment.table_axis is None or np.allclose(
            segment.table_axis, record.orientation.table_axis, atol=1e-9
        )
        if not (same_frame and same_table and np.allclose(segment.input_axis, first.input_axis)):
            return None
    to_enu = np.array(frame, dtype=np.float64).T  # columns: the frame's axes in ENU
    table = to_enu.T @ np.asarray(record.orientation.table_axis, dtype=np.float64)
    nominal = to_enu.T @ np.asarray(record.orientation.input_axis, dtype=np.float64)
    return _Mounting(table / np.linalg.norm(table), nominal / np.linalg.norm(nominal))


def _across(record: CampaignRecord) -> bool:
    mounting = mounting_of(record)
    return (
        mounting is not None
        and abs(float(mounting.table_axis @ mounting.nominal_axis)) < _PERPENDICULAR_TOLERANCE
    )


def _spans_plane(mountings: list[_Mounting]) -> bool:
    """Two table axes across the sensing axis that are not parallel (both orientations)."""
    axes = [m.table_axis for m in mountings]
    return any(
        np.linalg.norm(np.cross(a, b)) > 0.5 for i, a in enumerate(axes) for b in axes[i + 1 :]
    )


@dataclass(frozen=True)
class AxisEstimate:
    """The misalignment of one sensing axis from its mountings (rad, unit frame)."""

    nominal: Vector
    vector: Vector
    covariance: Vector
    mountings: int

    @property
    def half_cone(self) -> float:
        return float(np.linalg.norm(self.vector))

    @property
    def half_cone_uncertainty(self) -> float:
        norm = self.half_cone
        if norm == 0.0:
            return math.sqrt(float(np.trace(self.covariance)))
        direction = self.vector / norm
        return math.sqrt(max(float(direction @ self.covariance @ direction), 0.0))

    @property
    def axis(self) -> Vector:
        cone = min(self.half_cone, 1.0)
        return self.nominal * math.sqrt(1.0 - cone**2) + self.vector


def estimate_axis(
    nominal: Vector, table_axes: list[Vector], projections: list[float], sigmas: list[float]
) -> AxisEstimate:
    """The misalignment vector across `nominal` from projections on table axes across it."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(nominal[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = helper - nominal * float(helper @ nominal)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(nominal, e1)
    design = np.array([[float(k @ e1), float(k @ e2)] for k in table_axes])
    weights = 1.0 / np.maximum(np.asarray(sigmas, dtype=np.float64), 1e-30)
    a = design * weights[:, None]
    b = np.asarray(projections, dtype=np.float64) * weights
    solution, *_ = np.linalg.lstsq(a, b, rcond=None)
    covariance_2d = np.linalg.pinv(a.T @ a)
    basis = np.column_stack([e1, e2])
    return AxisEstimate(
        nominal=nominal,
        vector=np.asarray(basis @ solution, dtype=np.float64),
        covariance=np.asarray(basis @ covariance_2d @ basis.T, dtype=np.float64),
        mountings=len(table_axes),
    )


def angle_between(a: Vector, b: Vector) -> float:
    return math.atan2(float(np.linalg.norm(np.cross(a, b))), float(a @ b))


class AlignmentProcedure(Procedure):
    """Shared planning: records across the table in two orientations, per unit and axis."""

    clause = "5.4.5.3"
    kernel = "misalignment.axis_projection per mounting, least squares across the axis"
    roles: tuple[str, ...] = _MOTION_ROLES

    def _select(self, record: CampaignRecord) -> bool:
        return True

    def _missing(self) -> str:
        return ""

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        turning = [
            r
            for role in self.roles
            for r in context.records(role)
            if self._select(r) and any(s.rates for s in r.segments)
        ]
        if not turning:
            raise NotVerifiable(
                "no motion-table record with table rates" + self._missing() + " (5.4.5.3a)"
            )
        if all(r.orientation.frame is None for r in turning):
            raise NotVerifiable(
                "the campaign does not say how the unit frame was mounted on the table "
                "(records[].orientation.frame): the table axis cannot be expressed in the "
                "unit frame (5.4.5.3 note 2)"
            )
        across = [r for r in turning if _across(r) and turns_whole_revolutions(r)]
        groups: dict[tuple[str, str, str], list[_Mounting]] = {}
        for record in across:
            mounting = mounting_of(record)
            assert mounting is not None
            groups.setdefault(self._key(record), []).append(mounting)
        usable = [r for r in across if _spans_plane(groups[self._key(r)])]
        if not usable:
            raise NotVerifiable(
                "no unit axis was turned with its sensing axis perpendicular to the table axis "
                "in two perpendicular orientations" + self._missing() + " (5.4.5.3 note 1)"
            )
        return [
            (
                r,
                RecordTask(
                    "runs",
                    context.path_of(r),
                    (
                        (
                            "earth_rate",
                            earth_rate_on_axis(r.orientation.table_axis, context.latitude).estimate,
                        ),
                    ),
                ),
            )
            for r in usable
        ]

    def _key(self, record: CampaignRecord) -> tuple[str, str, str]:
        return (record.unit, record.axis, record.conditions.phase or "")

    def estimates(
        self, outcomes: Outcomes
    ) -> tuple[dict[tuple[str, str, str], AxisEstimate], dict[str, list[str]]]:
        """One misalignment estimate per (unit, axis, phase)."""
        data: dict[tuple[str, str, str], tuple[list[Vector], list[float], list[float]]] = {}
        nominal: dict[tuple[str, str, str], Vector] = {}
        files: dict[str, list[str]] = {}
        for record, values in usable(outcomes, RateRuns):
            mounting = mounting_of(record)
            assert mounting is not None
            key = self._key(record)
            try:
                projection = axis_projection(values.runs)
            except EcssGyroError as error:
                raise NotVerifiable(f"{record.file}: {error}") from None
            axes, found, sigmas = data.setdefault(key, ([], [], []))
            # The slope is s . k for the positive table rate about k.
            axes.append(mounting.table_axis)
            found.append(math.sin(projection.estimate))
            sigmas.append(projection.uncertainty)
            nominal[key] = mounting.nominal_axis
            files.setdefault(record.unit, []).append(record.file)
        estimates = {}
        for key, (axes, found, sigmas) in data.items():
            if _spans_plane([_Mounting(k, nominal[key]) for k in axes]):
                estimates[key] = estimate_axis(nominal[key], axes, found, sigmas)
        if not estimates:
            raise NotVerifiable("no unit axis has usable runs in two perpendicular orientations")
        return estimates, files


class AbsoluteMisalignment(AlignmentProcedure):
    """Half-cone angle between each estimated sensing axis and its nominal (5.4.5.2.1a)."""

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        estimates, files = self.estimates(outcomes)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        axes: list[AxisDirection] = []
        for (unit, axis, phase), estimate in sorted(estimates.items()):
            add_value(judgement, unit, estimate.half_cone, estimate.half_cone_uncertainty)
            axes.append(
                AxisDirection(
                    unit=unit,
                    axis=axis,
                    phase=phase or None,
                    misalignment_vector=estimate.vector.tolist(),
                    estimated_axis=estimate.axis.tolist(),
                    half_cone=estimate.half_cone,
                    half_cone_uncertainty=estimate.half_cone_uncertainty,
                )
            )
        judgement.plot = MisalignmentPlot(axes=axes)
        judgement.note = "half-cone angle of each axis from its nominal, in the unit frame"
        return judgement


def relative_errors(estimates: list[AxisEstimate]) -> list[tuple[float, float]]:
    """Angle between estimated axes minus the nominal angle, for each pair, with uncertainty."""
    pairs = []
    for i, first in enumerate(estimates):
        for second in estimates[i + 1 :]:
            error = angle_between(first.axis, second.axis) - angle_between(
                first.nominal, second.nominal
            )
            sigma = math.hypot(first.half_cone_uncertainty, second.half_cone_uncertainty)
            pairs.append((error, sigma))
    return pairs


class RelativeMisalignment(AlignmentProcedure):
    """Error of the angle between each pair of axes against nominal (5.4.5.2.1b)."""

    per_axis = False  # it compares the axes with each other

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        estimates, files = self.estimates(outcomes)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        by_unit: dict[tuple[str, str], list[AxisEstimate]] = {}
        for (unit, _axis, phase), estimate in sorted(estimates.items()):
            by_unit.setdefault((unit, phase), []).append(estimate)
        for (unit, _phase), axes in by_unit.items():
            for error, sigma in relative_errors(axes):
                add_value(judgement, unit, error, sigma)
        if not judgement.per_unit:
            raise NotVerifiable(
                "the relative misalignment needs two axes of one unit, each turned in two "
                "perpendicular orientations (5.4.5.3 note 1)"
            )
        judgement.note = "angle between estimated axes minus the nominal angle, per axis pair"
        return judgement


class MisalignmentRepeatability(AlignmentProcedure):
    """Move of the axes between before and after an environment (5.4.5.3c)."""

    def __init__(self, environment: str, relative: bool):
        self.environment = environment
        self.relative = relative
        self.per_axis = not relative  # the relative form compares the axes

    def _select(self, record: CampaignRecord) -> bool:
        label = (record.conditions.environment or "").lower()
        return record.conditions.phase is not None and any(
            word in label for word in ENVIRONMENT_WORDS[self.environment]
        )

    def _missing(self) -> str:
        return f" before and after {article(self.environment)} {self.environment} environment"

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        estimates, files = self.estimates(outcomes)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        units = sorted({(u, a) for u, a, p in estimates if p == "before"})
        before: dict[str, list[AxisEstimate]] = {}
        after: dict[str, list[AxisEstimate]] = {}
        for unit, axis in units:
            first = estimates[(unit, axis, "before")]
            second = estimates.get((unit, axis, "after"))
            if second is None:
                continue
            before.setdefault(unit, []).append(first)
            after.setdefault(unit, []).append(second)
            if not self.relative:
                change = second.vector - first.vector
                covariance = first.covariance + second.covariance
                norm = float(np.linalg.norm(change))
                direction = change / norm if norm else change
                sigma = math.sqrt(max(float(direction @ covariance @ direction), 0.0))
                add_value(judgement, unit, norm, sigma)
        if self.relative:
            for unit, axes in before.items():
                for (b, sb), (a, sa) in zip(
                    relative_errors(axes), relative_errors(after[unit]), strict=True
                ):
                    add_value(judgement, unit, a - b, math.hypot(sa, sb))
        if not judgement.per_unit:
            raise NotVerifiable(
                f"no unit axis has misalignment estimates both before and after the "
                f"{self.environment} environment (5.4.5.3c)"
            )
        judgement.note = (
            "change of the angles between axes from before to after"
            if self.relative
            else "angle by which each sensing axis moved from before to after"
        )
        return judgement


#: Dated records closer than this belong to one alignment measurement (its mountings).
_SAME_MEASUREMENT = 12 * 3600.0

#: The probability a half-cone knowledge value covers, by performance type (the others use
#: the confidence level): 1 sigma and 68 % are the 68.27 % quantile.
_COVERAGE = {"1-sigma": 0.6827, "68%": 0.6827, "95%": 0.95, "99.7%": 0.997}


def rayleigh_quantile(sigma: float, probability: float) -> float:
    """Half-cone angle a 2-D Gaussian error of `sigma` per component stays under with
    `probability`: sigma sqrt(-2 ln(1 - p)) (the Rayleigh distribution)."""
    return sigma * math.sqrt(-2.0 * math.log(1.0 - probability))


def measurements(starts: list[float]) -> dict[float, int]:
    """Each record date's alignment measurement: sorted dates, a gap over 12 h opens one."""
    numbers: dict[float, int] = {}
    previous, number = -math.inf, -1
    for start in sorted(starts):
        if start - previous > _SAME_MEASUREMENT:
            number += 1
        numbers[start] = number
        previous = start
    return numbers


class AlignmentKnowledge(AlignmentProcedure):
    """How well the axis directions are known (5.4.5.2.2), from dated alignment measurements
    against the reference cube (role alignment, `conditions.elapsed`).

    The delivered alignment is one such measurement; its error is what the scatter of the
    repeated measurements shows: per axis, the departures of each measurement's misalignment
    vector from their mean, 2 (n - 1) degrees of freedom over n measurements, give the error
    per component, never less than the analysis' own noise. The knowledge is the half-cone
    angle that error stays under with the requirement's probability (Rayleigh quantile).
    Over the life (5.4.5.2.2a) what the flight does to the mounting (launch loads, weightless
    relaxation, the structure drying out in vacuum, temperature gradients) enters through the
    supplier's declared EOL allowances, which the engine adds (the metric holds over the
    life); a month of ground measurements cannot show it.
    """

    clause = "5.4.5.2.2"
    kernel = "misalignment.axis_projection per dated measurement, scatter about the mean"
    roles = ("alignment",)

    def __init__(self, over_life: bool):
        self.over_life = over_life
        self.measurement_of: dict[float, int] = {}

    def _select(self, record: CampaignRecord) -> bool:
        return record.conditions.elapsed is not None

    def _missing(self) -> str:
        return " dated by the campaign (role alignment, records[].conditions.elapsed)"

    def _key(self, record: CampaignRecord) -> tuple[str, str, str]:
        elapsed = record.conditions.elapsed
        start = 0.0 if elapsed is None else elapsed.si
        return (record.unit, record.axis, f"measurement {self.measurement_of.get(start, -1)}")

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        self.measurement_of = measurements(
            [
                r.conditions.elapsed.si
                for r in context.records("alignment")
                if r.conditions.elapsed is not None
            ]
        )
        return super().plan(requirement, context)

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        estimates, files = self.estimates(outcomes)
        by_axis: dict[tuple[str, str], list[AxisEstimate]] = {}
        for (unit, axis, _measurement), estimate in sorted(estimates.items()):
            by_axis.setdefault((unit, axis), []).append(estimate)
        effective = context.spec.effective(requirement)
        kind = str(effective.performance_type or "max")
        probability = _COVERAGE.get(kind, confidence_level(requirement, context))
        judgement = Judgement({}, kernel=self.kernel, records=files, performance_type="max")
        counts = []
        for (unit, _axis), found in by_axis.items():
            if len(found) < 2:
                continue
            vectors = np.array([e.vector for e in found])
            departures = vectors - vectors.mean(axis=0)
            dof = 2 * (len(found) - 1)
            scatter = math.sqrt(float(np.sum(departures**2)) / dof)
            noise = math.sqrt(float(np.mean([np.trace(e.covariance) for e in found])) / 2.0)
            sigma = max(scatter, noise)
            value = rayleigh_quantile(sigma, probability)
            add_value(judgement, unit, value, value / math.sqrt(2.0 * dof))
            counts.append(len(found))
        if not judgement.per_unit:
            raise NotVerifiable(
                "no unit axis has two dated alignment measurements against the reference "
                "cube at least (5.4.5.2.2)"
            )
        many = f"{min(counts)}" if min(counts) == max(counts) else f"{min(counts)} to {max(counts)}"
        judgement.note = (
            f"half-cone angle the error of one alignment measurement stays under with "
            f"{probability:.4g} probability, from the scatter of {many} dated measurements "
            "per axis about their mean (Rayleigh quantile)"
        )
        if self.over_life:
            judgement.note += (
                "; what the flight does to the mounting over the life (launch loads, "
                "relaxation in weightlessness, drying out in vacuum, temperature gradients) "
                "enters as the declared EOL allowances"
            )
        return judgement


def _procedures() -> ProcedureTable:
    table: ProcedureTable = {
        "misalignment.absolute": AbsoluteMisalignment,
        "misalignment.relative": RelativeMisalignment,
        "misalignment.knowledge.absolute": lambda: AlignmentKnowledge(over_life=True),
        "misalignment.knowledge.delivery": lambda: AlignmentKnowledge(over_life=False),
    }
    for environment in ("mechanical", "thermal-vacuum"):
        for kind in ("absolute", "relative"):
            table[f"misalignment.repeatability.{kind}.{environment}"] = partial(
                MisalignmentRepeatability, environment, kind == "relative"
            )
    return table


PROCEDURES: ProcedureTable = _procedures()
