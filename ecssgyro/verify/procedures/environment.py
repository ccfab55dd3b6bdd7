"""Bias sensitivity to the environment (5.4.2.2.6): magnetic flux density, specific force and
micro-vibration, each from a record whose segments hold one environment level apiece.

- magnetic (5.4.2.2.6a): the Helmholtz coil's field steps along the unit's X, Y and Z; the
  bias of each segment regressed on the field vector, b = b0 + k . B, gives each sensing
  axis a sensitivity vector k, and |k| is judged (the largest change per tesla in any
  direction);
- specific force (5.4.2.2.6b): static positions with each unit axis up and down; the
  specific force of each position is g0 times the up component of the unit's axes, and the
  same regression gives the g-sensitivity. The squared terms of the specific force are equal
  in opposite positions, so they do not enter it; over a range beyond 1 g0 they are not
  measured (a centrifuge would be needed), and the verdict says so;
- micro-vibration (5.4.2.2.6c): quiet windows and windows under the named micro-vibration
  environment; the weighted mean bias under it less the quiet one is the change judged.

Each segment's bias drops its first `_SETTLE` seconds (the coil's or the shaker's switching
transient) and has the Earth rate on its own input axis removed, as the positions change it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ecssgyro.analysis.earth import earth_rate_on_axis
from ecssgyro.analysis.environment import VectorSensitivity, bias_change, vector_sensitivity
from ecssgyro.core.constants import STANDARD_GRAVITY
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.quantities import Quantity
from ecssgyro.core.units import from_si
from ecssgyro.data.campaign import CampaignRecord, SegmentSummary
from ecssgyro.spec.model import (
    Requirement,
    WithAccelerationRange,
    WithEnvironment,
    WithMagneticRange,
)
from ecssgyro.verify.analyses.base import window_parameters
from ecssgyro.verify.analyses.environment import SegmentBiases
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    show_value,
    usable,
)
from ecssgyro.verify.procedures.bias import check_bias_noise
from ecssgyro.verify.tasks import RecordTask

#: Seconds dropped at the start of each segment (switching transients of the bench).
_SETTLE = 30.0


@dataclass(frozen=True)
class _Window:
    """One static segment of a record, as the analysis averages it."""

    segment: SegmentSummary
    frame: tuple[tuple[float, float, float], ...] | None


def _windows(record: CampaignRecord) -> list[_Window]:
    """The static segments long enough to average after the settling time."""
    return [
        _Window(segment, segment.frame or record.orientation.frame)
        for segment in record.segments
        if segment.kind == "static" and segment.duration.si > 2.0 * _SETTLE
    ]


class _SegmentBias(Procedure):
    """Plan: the bias of every static segment of the records of one role."""

    role = ""
    test = ""
    """What the campaign must contain, for the not-verifiable message."""

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = [r for r in context.records(self.role) if len(_windows(r)) >= 2]
        if not records:
            raise NotVerifiable(
                f"no {self.role} record in the campaign ({self.clause}): {self.test}"
            )
        plan: Plan = []
        for record in records:
            windows = [
                (
                    w.segment.start.si,
                    w.segment.duration.si,
                    earth_rate_on_axis(w.segment.input_axis, context.latitude).estimate,
                )
                for w in _windows(record)
            ]
            parameters = (("settle", _SETTLE), *window_parameters("", windows))
            plan.append((record, RecordTask("segment_bias", context.path_of(record), parameters)))
        return plan


class _VectorSensitivity(_SegmentBias):
    """Judge: |k| of b = b0 + k . s per unit axis, s the stimulus vector of each segment."""

    quantity = ""
    largest_key = ""
    """Name of the judgement parameter giving the largest stimulus applied, with its SI unit."""

    def applied(self, window: _Window) -> tuple[float, float, float]:
        raise NotImplementedError

    def required_range(self, requirement: Requirement) -> Quantity | None:
        raise NotImplementedError

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel)
        fits: list[tuple[str, str, VectorSensitivity]] = []
        for record, values in usable(outcomes, SegmentBiases):
            applied = [self.applied(w) for w in _windows(record)]
            try:
                fit = vector_sensitivity(
                    applied,
                    values.estimates,
                    values.uncertainties,
                    quantity=self.quantity,
                    must_contain=self.test,
                )
            except EcssGyroError as error:
                raise NotVerifiable(f"{record.unit} axis {record.axis}: {error}") from None
            add_value(judgement, record.unit, fit.magnitude, fit.magnitude_uncertainty)
            judgement.records.setdefault(record.unit, []).append(record.file)
            fits.append((record.unit, record.axis, fit))
        unit, axis, worst = max(fits, key=lambda found: found[2].magnitude)
        components = ", ".join(
            f"{name} {show_value(requirement, value)}"
            for name, value in zip("XYZ", worst.sensitivity, strict=True)
        )
        judgement.note = (
            f"magnitude of the sensitivity vector k of b = b0 + k . s per unit axis, by "
            f"weighted least squares over the segments; the largest magnitude is {unit} "
            f"{axis}'s ({components})"
        )
        largest = min(fit.largest_applied for _, _, fit in fits)
        judgement.parameters = {"settle_s": _SETTLE, self.largest_key: largest}
        self.check_range(requirement, judgement, largest)
        check_bias_noise(judgement, requirement)
        return judgement

    def check_range(self, requirement: Requirement, judgement: Judgement, largest: float) -> None:
        """At best partially compliant when the test stays short of the required range."""
        band = self.required_range(requirement)
        if not isinstance(band, Quantity) or band.si <= 0.0:
            return
        unit = band.text.split(maxsplit=1)[-1]
        tested = f"{from_si(largest, unit):.3g} {unit}"
        if largest < 0.99 * band.si:
            judgement.inconclusive = True
            judgement.note += (
                f"; the test applies {tested} at most, short of the range {band}: "
                + self.beyond_tested()
            )
        elif largest > 1.01 * band.si:
            judgement.note += (
                f"; applied up to {tested}, beyond the range {band}: the sensitivity is the "
                "slope of a linear fit over the wider span"
            )

    def beyond_tested(self) -> str:
        return "the response beyond it is not measured"


class MagneticSensitivity(_VectorSensitivity):
    """Bias sensitivity to magnetic flux density, from Helmholtz-coil field steps."""

    clause = "5.4.2.2.6a"
    kernel = "environment.vector_sensitivity over field steps"
    role = "magnetic"
    quantity = "magnetic flux density"
    largest_key = "largest_field_T"
    test = (
        "the test must apply field steps of both signs along the unit's X, Y and Z "
        "(magnetic_field of each segment) with zero-field windows"
    )

    def applied(self, window: _Window) -> tuple[float, float, float]:
        field = window.segment.magnetic_field
        if field is None:
            return (0.0, 0.0, 0.0)
        return (field[0].si, field[1].si, field[2].si)

    def required_range(self, requirement: Requirement) -> Quantity | None:
        band = requirement.magnetic_range if isinstance(requirement, WithMagneticRange) else None
        return band if isinstance(band, Quantity) else None


class SpecificForceSensitivity(_VectorSensitivity):
    """Bias sensitivity to specific force, from static positions with each axis up and down."""

    clause = "5.4.2.2.6b"
    kernel = "environment.vector_sensitivity over static positions"
    role = "specific-force"
    quantity = "specific force"
    largest_key = "largest_specific_force_m_s2"
    test = (
        "the test must hold static positions with each of the unit's axes up and then down "
        "(the frame of each segment)"
    )

    def applied(self, window: _Window) -> tuple[float, float, float]:
        if window.frame is None:
            raise NotVerifiable(
                "a specific-force record gives no unit reference frame for its positions "
                "(orientation.frame, or frame per segment)"
            )
        # the gravity reaction points up: its component along each unit axis
        x, y, z = (STANDARD_GRAVITY * axis[2] for axis in window.frame)
        return (x, y, z)

    def required_range(self, requirement: Requirement) -> Quantity | None:
        band = (
            requirement.acceleration_range
            if isinstance(requirement, WithAccelerationRange)
            else None
        )
        return band if isinstance(band, Quantity) else None

    def beyond_tested(self) -> str:
        return (
            "static positions give 1 g0, and the squared terms of the specific force above it "
            "need a centrifuge"
        )


def _label(text: str) -> str:
    return re.sub(r"\s+", " ", text).strip().casefold()


class MicrovibrationSensitivity(_SegmentBias):
    """Bias change under micro-vibration: windows under it against quiet ones."""

    clause = "5.4.2.2.6c"
    kernel = "environment.bias_change between shaken and quiet segments"
    role = "micro-vibration"
    test = (
        "the test must alternate quiet segments and segments under the micro-vibration "
        "environment (microvibration of each segment)"
    )

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        wanted = requirement.environment if isinstance(requirement, WithEnvironment) else None
        judgement = Judgement({}, kernel=self.kernel)
        seen: set[str] = set()
        for record, values in usable(outcomes, SegmentBiases):
            windows = _windows(record)
            labels = [w.segment.microvibration for w in windows]
            seen |= {label for label in labels if label}
            shaken = [
                label is not None and (wanted is None or _label(label) == _label(wanted))
                for label in labels
            ]
            quiet = [label is None for label in labels]
            chosen = [i for i, (s, q) in enumerate(zip(shaken, quiet, strict=True)) if s or q]
            if not any(shaken):
                continue
            try:
                found = bias_change(
                    [values.estimates[i] for i in chosen],
                    [values.uncertainties[i] for i in chosen],
                    [shaken[i] for i in chosen],
                    what=f"{record.unit} axis {record.axis}",
                )
            except EcssGyroError as error:
                raise NotVerifiable(str(error)) from None
            add_value(judgement, record.unit, abs(found.change), found.uncertainty)
            judgement.records.setdefault(record.unit, []).append(record.file)
        if not judgement.per_unit:
            named = f" '{wanted}'" if wanted else ""
            raise NotVerifiable(
                f"no micro-vibration record under the environment{named} the requirement "
                f"names (the records apply: {', '.join(sorted(seen)) or 'none'})"
            )
        rms = sorted(
            {
                w.segment.vibration_rms.text
                for r, _ in outcomes
                for w in _windows(r)
                if w.segment.vibration_rms is not None
            }
        )
        judgement.note = (
            "change of the weighted mean bias from the quiet segments to those under the "
            f"micro-vibration (rms {', '.join(rms) or 'not stated'}), per unit axis"
        )
        judgement.parameters = {"settle_s": _SETTLE}
        check_bias_noise(judgement, requirement)
        return judgement


PROCEDURES: ProcedureTable = {
    "bias.magnetic-sensitivity": MagneticSensitivity,
    "bias.specific-force-sensitivity": SpecificForceSensitivity,
    "bias.microvibration-sensitivity": MicrovibrationSensitivity,
}
