"""Thermal procedures: bias and scale factor against temperature and its slope (5.4.2.3.2g-h,
5.4.4.2.5).

Thermal records are cut into plateaus and ramps by the slope of the gyro's own temperature
measurement, in windows of 60 s: under 0.1 K/min is a plateau (its first 120 s dropped, so
that the unit is stabilised inside), over 0.3 K/min a ramp. The bias of each plateau,
regressed on its mean temperature, gives the thermal sensitivity; the requirement's value
is that slope across the required temperature range (signed, so that the engine applies
the performance type to the ensemble of axes and units). The bias of each ramp, with the
plateau slope removed, regressed on the ramp's temperature slope, gives the gradient
sensitivity, from rising and falling ramps both. Motion-table runs on several plateaus give
one scale factor per temperature and their slope.

"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ecssgyro.analysis.common import regress_sensitivity
from ecssgyro.analysis.scale_factor import RunMean, fit_scale_factor
from ecssgyro.analysis.scale_factor import thermal_sensitivity as sf_thermal_sensitivity
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.quantities import Range
from ecssgyro.spec.model import Requirement, WithTemperatureRange
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    along_table_axis,
    table_earth_rate,
    usable,
)
from ecssgyro.verify.tasks import RecordTask

_THERMAL_ROLES = ("thermal-plateau", "thermal-ramp")

_PARAMETERS = (
    ("window", 60.0),
    ("plateau_slope", 0.1 / 60),
    ("ramp_slope", 0.3 / 60),
    ("settle", 120.0),
)

#: Temperatures closer than this belong to one plateau when grouping scale factor runs (K).
_SAME_PLATEAU = 2.0


def range_width(requirement: Requirement) -> float:
    band = requirement.temperature_range if isinstance(requirement, WithTemperatureRange) else None
    if not isinstance(band, Range):
        raise NotVerifiable("the requirement gives no temperature range")
    return abs(band.high.si - band.low.si)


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
        self, outcomes: Outcomes, key: str
    ) -> tuple[dict[tuple[str, str], list[Any]], dict[str, list[str]]]:
        data: dict[tuple[str, str], list[Any]] = {}
        files: dict[str, list[str]] = {}
        for record, values in usable(outcomes):
            data.setdefault((record.unit, record.axis), []).extend(values[key])
            files.setdefault(record.unit, []).append(record.file)
        return data, files


def _plateau_slope(plateaus: list[dict[str, float]]) -> tuple[float, float, float]:
    """(slope, uncertainty, temperature span) of plateau bias against temperature."""
    fit = regress_sensitivity(
        [p["temperature"] for p in plateaus],
        [p["bias"] for p in plateaus],
        [p["uncertainty"] for p in plateaus],
        quantity="temperature",
        must_contain="the test must contain stabilised plateaus at two temperatures at least",
    )
    return fit.estimate, fit.uncertainty, float(np.ptp(fit.applied))


class BiasThermalSensitivity(_Thermal):
    """Bias change across the required temperature range, from plateaus (5.4.2.2.5a)."""

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        width = range_width(requirement)
        data, files = self._gather(outcomes, "plateaus")
        judgement = Judgement({}, kernel=self.kernel, records=files)
        plot: dict[str, Any] = {"kind": "thermal", "series": []}
        narrow = []
        for (unit, axis), plateaus in sorted(data.items()):
            try:
                slope, sigma, span = _plateau_slope(plateaus)
            except EcssGyroError as error:
                raise NotVerifiable(f"{unit} axis {axis}: {error}") from None
            add_value(judgement, unit, slope * width, sigma * width)
            plot["series"].append(
                {"unit": unit, "axis": axis, "slope": slope, "plateaus": plateaus}
            )
            if span < 0.5 * width:
                narrow.append(f"{unit} {axis}")
        judgement.plot = plot
        judgement.parameters = dict(_PARAMETERS) | {"temperature_range_K": width}
        judgement.note = "plateau bias slope times the width of the required range"
        if narrow:
            judgement.inconclusive = True
            judgement.note += (
                f"; the plateaus of {', '.join(narrow)} span less than half the range: "
                "the slope is extrapolated"
            )
        return judgement


class BiasGradientSensitivity(_Thermal):
    """Bias against the temperature slope, rising and falling ramps (5.4.2.3.2h)."""

    clause = "5.4.2.3.2h"

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        ramps, files = self._gather(outcomes, "ramps")
        plateaus, _ = self._gather(outcomes, "plateaus")
        judgement = Judgement({}, kernel=self.kernel, records=files)
        uncorrected = []
        for (unit, axis), found in sorted(ramps.items()):
            slopes = np.array([r["slope"] for r in found])
            if not (np.any(slopes > 0) and np.any(slopes < 0)):
                continue
            try:
                thermal, _, _ = _plateau_slope(plateaus.get((unit, axis), []))
            except EcssGyroError:
                thermal = 0.0
                uncorrected.append(f"{unit} {axis}")
            reference = float(np.mean([r["temperature"] for r in found]))
            corrected = [r["bias"] - thermal * (r["temperature"] - reference) for r in found]
            try:
                fit = regress_sensitivity(
                    slopes,
                    corrected,
                    [r["uncertainty"] for r in found],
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
    """Scale factor change across the required range, from runs on plateaus (5.4.4.2.5a)."""

    clause = "5.4.4.2.5a"
    kernel = "scale_factor.fit_scale_factor per plateau, thermal_sensitivity"
    scale_factor = True

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        width = range_width(requirement)
        data, files = self._gather(outcomes, "runs")
        judgement = Judgement({}, kernel=self.kernel, records=files)
        for (unit, axis), runs in sorted(data.items()):
            levels = _by_temperature(runs)
            fits, temperatures = [], []
            for level in levels:
                try:
                    fits.append(fit_scale_factor(level))
                except EcssGyroError:
                    continue
                temperatures.append(float(np.mean([r.temperature for r in level])))
            if len(fits) < 2:
                continue
            try:
                found = sf_thermal_sensitivity(temperatures, fits)
            except EcssGyroError as error:
                raise NotVerifiable(f"{unit} axis {axis}: {error}") from None
            add_value(judgement, unit, found.estimate * width, found.uncertainty * width)
        if not judgement.per_unit:
            raise NotVerifiable(
                "no unit axis has motion-table runs at opposite rates on two temperature "
                "plateaus at least (5.4.4.2.5)"
            )
        judgement.note = "slope of the scale factor error over temperature times the range width"
        return judgement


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


PROCEDURES: dict[str, Any] = {
    "bias.thermal-sensitivity": BiasThermalSensitivity,
    "bias.thermal-gradient-sensitivity": BiasGradientSensitivity,
    "scale-factor.thermal-sensitivity": ScaleFactorThermalSensitivity,
}
