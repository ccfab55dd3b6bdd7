"""Thermal procedures: bias and scale factor against temperature and its slope (5.4.2.3.2g-h,
5.4.4.2.5).

Thermal records are cut into plateaus and ramps by the slope of the gyro's own temperature
measurement, in windows of 60 s: under 0.1 K/min is a plateau (its first 120 s dropped, so
that the unit is stabilised inside), over 0.3 K/min a ramp. The bias of each plateau at its
mean temperature gives the thermal variation; its slope over temperature is drawn in the
report. The bias of each ramp, with the
plateau slope removed, regressed on the ramp's temperature slope, gives the gradient
sensitivity, from rising and falling ramps both. Motion-table runs on several plateaus give
one scale factor per temperature.

A variation over a temperature range (5.4.2.2.5a, 5.4.4.2.5a, 5.4.5.2.5) is the largest
change between two levels measured inside the range, not a slope times the range width: a
curve that rises and falls back over the range has a small slope and a large change. Levels
that stop short of the range's ends leave the change beyond them unmeasured, and say so.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TypeVar

import numpy as np

from ecssgyro.analysis.common import regress_sensitivity
from ecssgyro.analysis.scale_factor import RunMean, fit_scale_factor
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.quantities import Range
from ecssgyro.spec.model import Requirement, WithTemperatureRange
from ecssgyro.verify.analyses.thermal import ThermalSegments
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.plot_data import PlateauBias, RampBias, ThermalPlot, ThermalSeries
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    along_table_axis,
    table_earth_rate,
    usable,
)
from ecssgyro.verify.tasks import RecordTask

T = TypeVar("T")

_THERMAL_ROLES = ("thermal-plateau", "thermal-ramp")

_PARAMETERS = (
    ("window", 60.0),
    ("plateau_slope", 0.1 / 60),
    ("ramp_slope", 0.3 / 60),
    ("settle", 120.0),
)

#: Temperatures closer than this belong to one plateau when grouping scale factor runs (K).
_SAME_PLATEAU = 2.0
#: Levels that stop short of a range end by more than this fraction of the width leave the
#: change beyond them unmeasured; levels beyond an end by at most as much still count.
_COVERAGE = 0.1


def temperature_range(requirement: Requirement) -> tuple[float, float]:
    """(lowest, highest) temperature of the requirement's range, K."""
    band = requirement.temperature_range if isinstance(requirement, WithTemperatureRange) else None
    if not isinstance(band, Range):
        raise NotVerifiable("the requirement gives no temperature range")
    low, high = sorted((band.low.si, band.high.si))
    return low, high


def levels_in_range(temperatures: list[float], band: tuple[float, float], what: str) -> list[int]:
    """Indices of the levels inside the range, or beyond an end by at most a tenth of its
    width: the gyro's own temperature runs above the environment's by its self-heating, so
    a plateau set at the end of the range reads a few kelvin past it (the change then spans a
    little more than the range: the safe side)."""
    low, high = band
    slack = _COVERAGE * (high - low)
    inside = [i for i, t in enumerate(temperatures) if low - slack <= t <= high + slack]
    if len(inside) < 2:
        raise NotVerifiable(
            f"{what} at {len(inside)} temperature(s) inside the range {_celsius(low)} to "
            f"{_celsius(high)}: the variation over the range needs two at least"
        )
    return inside


def scalar_change(values: list[float], sigmas: list[float]) -> tuple[float, float]:
    """Largest change between two levels (highest less lowest) and its 1-sigma."""
    high, low = int(np.argmax(values)), int(np.argmin(values))
    return values[high] - values[low], math.hypot(sigmas[high], sigmas[low])


def short_of_range(temperatures: list[float], band: tuple[float, float]) -> bool:
    low, high = band
    margin = _COVERAGE * (high - low)
    return min(temperatures) > low + margin or max(temperatures) < high - margin


@dataclass
class RangeCoverage:
    """Which series (unit axes, axis pairs) were measured over the whole range: those whose
    levels stop short of an end leave the change beyond them unmeasured."""

    band: tuple[float, float]
    short: list[str] = field(default_factory=list)
    spans: list[tuple[float, float]] = field(default_factory=list)

    def inside(self, name: str, temperatures: list[float], what: str) -> list[int]:
        """Indices of the series' levels inside the range (two at least), noted for `apply`."""
        chosen = levels_in_range(temperatures, self.band, f"{name} {what}")
        used = [temperatures[i] for i in chosen]
        self.spans.append((min(used), max(used)))
        if short_of_range(used, self.band):
            self.short.append(name)
        return chosen

    def apply(self, judgement: Judgement) -> None:
        """At best partially compliant, and why, when a series stops short of the range."""
        if not self.short:
            return
        low, high = self.band
        judgement.inconclusive = True
        judgement.note += (
            f"; the levels of {', '.join(self.short)} stop short of the range {_celsius(low)} "
            f"to {_celsius(high)} (tested {_celsius(min(s[0] for s in self.spans))} to "
            f"{_celsius(max(s[1] for s in self.spans))}): the change beyond them is not measured"
        )


def _celsius(kelvin: float) -> str:
    return f"{kelvin - 273.15:g} degC"


class _Thermal(Procedure):
    clause = "5.4.2.3.2g"
    kernel = "bias.temperature_segments, weighted regression"
    scale_factor = False

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = [
            r
            for role in _THERMAL_ROLES
            for r in context.records(role)
            if not self.scale_factor or along_table_axis(r)
        ]
        if not records:
            along = " with the sensing axis along the table axis" if self.scale_factor else ""
            raise NotVerifiable(
                f"no thermal-plateau or thermal-ramp record{along} in the campaign ({self.clause})"
            )
        return [
            (
                r,
                RecordTask(
                    "thermal",
                    context.path_of(r),
                    (
                        ("earth_rate", context.earth_rate(r)),
                        ("table_earth_rate", table_earth_rate(r, context)),
                        *_PARAMETERS,
                    ),
                ),
            )
            for r in records
        ]

    def _gather(
        self, outcomes: Outcomes, part: Callable[[ThermalSegments], Sequence[T]]
    ) -> tuple[dict[tuple[str, str], list[T]], dict[str, list[str]]]:
        """One part of the records' segments (plateaus, ramps or runs) per unit and axis."""
        data: dict[tuple[str, str], list[T]] = {}
        files: dict[str, list[str]] = {}
        for record, values in usable(outcomes, ThermalSegments):
            data.setdefault((record.unit, record.axis), []).extend(part(values))
            files.setdefault(record.unit, []).append(record.file)
        return data, files


def _plateau_slope(plateaus: list[PlateauBias]) -> tuple[float, float, float]:
    """(slope, uncertainty, temperature span) of plateau bias against temperature."""
    fit = regress_sensitivity(
        [p.temperature for p in plateaus],
        [p.bias for p in plateaus],
        [p.uncertainty for p in plateaus],
        quantity="temperature",
        must_contain="the test must contain stabilised plateaus at two temperatures at least",
    )
    return fit.estimate, fit.uncertainty, float(np.ptp(fit.applied))


class BiasThermalSensitivity(_Thermal):
    """Largest bias change between plateaus inside the required range (5.4.2.2.5a)."""

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        band = temperature_range(requirement)
        data, files = self._gather(outcomes, _plateaus)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        series: list[ThermalSeries] = []
        coverage = RangeCoverage(band)
        for (unit, axis), plateaus in sorted(data.items()):
            temperatures = [p.temperature for p in plateaus]
            inside = coverage.inside(f"{unit} {axis}", temperatures, "has plateaus")
            change, sigma = scalar_change(
                [plateaus[i].bias for i in inside], [plateaus[i].uncertainty for i in inside]
            )
            add_value(judgement, unit, change, sigma)
            slope, _, _ = _plateau_slope(plateaus)
            series.append(ThermalSeries(unit=unit, axis=axis, slope=slope, plateaus=plateaus))
        judgement.plot = ThermalPlot(series=series)
        judgement.parameters = dict(_PARAMETERS) | {"temperature_range_K": band[1] - band[0]}
        judgement.note = (
            "largest change of the plateau bias between two plateaus inside the range "
            "(highest less lowest)"
        )
        coverage.apply(judgement)
        return judgement


class BiasGradientSensitivity(_Thermal):
    """Bias against the temperature slope, rising and falling ramps (5.4.2.3.2h)."""

    clause = "5.4.2.3.2h"

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        ramps, files = self._gather(outcomes, _ramps)
        plateaus, _ = self._gather(outcomes, _plateaus)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        uncorrected = []
        for (unit, axis), found in sorted(ramps.items()):
            slopes = np.array([r.slope for r in found])
            if not (np.any(slopes > 0) and np.any(slopes < 0)):
                continue
            try:
                thermal, _, _ = _plateau_slope(plateaus.get((unit, axis), []))
            except EcssGyroError:
                thermal = 0.0
                uncorrected.append(f"{unit} {axis}")
            reference = float(np.mean([r.temperature for r in found]))
            corrected = [r.bias - thermal * (r.temperature - reference) for r in found]
            try:
                fit = regress_sensitivity(
                    slopes,
                    corrected,
                    [r.uncertainty for r in found],
                    quantity="temperature rate",
                    must_contain="the test must contain rising and falling ramps",
                )
            except EcssGyroError as error:
                raise NotVerifiable(f"{unit} axis {axis}: {error}") from None
            add_value(judgement, unit, fit.estimate, fit.uncertainty)
        if not judgement.per_unit:
            raise NotVerifiable(
                "no unit axis has both a rising and a falling temperature ramp (5.4.2.3.2h)"
            )
        judgement.parameters = dict(_PARAMETERS)
        judgement.note = "ramp bias against temperature slope, plateau sensitivity removed"
        if uncorrected:
            judgement.note += f"; no plateaus for {', '.join(uncorrected)}: not corrected"
        return judgement


class ScaleFactorThermalSensitivity(_Thermal):
    """Largest scale factor change between plateaus inside the required range (5.4.4.2.5a)."""

    clause = "5.4.4.2.5a"
    kernel = "scale_factor.fit_scale_factor per plateau, largest change"
    scale_factor = True

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        band = temperature_range(requirement)
        data, files = self._gather(outcomes, _runs)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        coverage = RangeCoverage(band)
        for (unit, axis), runs in sorted(data.items()):
            fits, temperatures = [], []
            for level in _by_temperature(runs):
                try:
                    fits.append(fit_scale_factor(level))
                except EcssGyroError:
                    continue
                temperatures.append(float(np.mean([r.temperature for r in level])))
            if len(fits) < 2:
                continue
            inside = coverage.inside(f"{unit} {axis}", temperatures, "has scale factors")
            change, sigma = scalar_change(
                [fits[i].error for i in inside], [fits[i].error_uncertainty for i in inside]
            )
            add_value(judgement, unit, change, sigma)
        if not judgement.per_unit:
            raise NotVerifiable(
                "no unit axis has motion-table runs at opposite rates on two temperature "
                "plateaus at least (5.4.4.2.5)"
            )
        judgement.note = (
            "largest change of the scale factor error between two plateaus inside the range"
        )
        coverage.apply(judgement)
        return judgement


def _plateaus(values: ThermalSegments) -> list[PlateauBias]:
    return values.plateaus


def _ramps(values: ThermalSegments) -> list[RampBias]:
    return values.ramps


def _runs(values: ThermalSegments) -> list[RunMean]:
    return values.runs


def _by_temperature(runs: list[RunMean]) -> list[list[RunMean]]:
    """Runs grouped by plateau: sorted by temperature, split at gaps over 2 K."""
    ordered = sorted(
        (r for r in runs if r.temperature is not None and math.isfinite(r.temperature)),
        key=lambda r: float(r.temperature or 0.0),
    )
    groups: list[list[RunMean]] = []
    for run in ordered:
        if groups and float(run.temperature or 0.0) - float(groups[-1][-1].temperature or 0.0) < (
            _SAME_PLATEAU
        ):
            groups[-1].append(run)
        else:
            groups.append([run])
    return groups


PROCEDURES: ProcedureTable = {
    "bias.thermal-sensitivity": BiasThermalSensitivity,
    "bias.thermal-gradient-sensitivity": BiasGradientSensitivity,
    "scale-factor.thermal-sensitivity": ScaleFactorThermalSensitivity,
}
