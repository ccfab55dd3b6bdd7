"""The plot data a requirement's result carries, one typed model per kind of plot, in SI.

A procedure fills one of these; the results JSON keeps it (tagged by `kind`); the report
draws the kinds it knows (`report.plots`). Two of them are also what an analysis gives
(a plateau's bias, a warm-up): the analysis and the plot share the class, so the plot holds
exactly what was measured.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field


class PlotModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class AdevCurve(PlotModel):
    """The overlapping ADEV of one record, its confidence band and the fitted model's ADEV."""

    unit: str
    file: str
    tau: list[float]
    adev: list[float]
    low: list[float]
    high: list[float]
    model: list[float]


class AdevPlot(PlotModel):
    kind: Literal["adev"] = "adev"
    template_tau: list[float]
    template_adev: list[float]
    curves: list[AdevCurve]


class PsdCurve(PlotModel):
    """The rate PSD of one record in log-spaced bands, with the bands' joint interval."""

    unit: str
    file: str
    frequency: list[float]
    psd: list[float]
    low: list[float]
    high: list[float]


class PsdPlot(PlotModel):
    kind: Literal["psd"] = "psd"
    template_frequency: list[float]
    template_psd: list[float]
    curves: list[PsdCurve]


class PlateauBias(PlotModel):
    """The bias over one stretch of a thermal record (rad/s), at its mean temperature (K)."""

    bias: float
    uncertainty: float
    temperature: float
    start: float
    end: float


class RampBias(PlateauBias):
    """The bias over a temperature ramp, with the ramp's temperature slope (K/s)."""

    slope: float


class ThermalSeries(PlotModel):
    """The plateaus of one unit axis and the slope of bias against temperature fitted to them."""

    unit: str
    axis: str
    slope: float
    plateaus: list[PlateauBias]


class ThermalPlot(PlotModel):
    kind: Literal["thermal"] = "thermal"
    series: list[ThermalSeries]


class NonLinearitySeries(PlotModel):
    unit: str
    axis: str
    rates: list[float]
    non_linearity: list[float]


class NonLinearityPlot(PlotModel):
    kind: Literal["non-linearity"] = "non-linearity"
    series: list[NonLinearitySeries]


class AntiAliasingChecks(PlotModel):
    """The template checks of one sine record or analysis document: (what, frequency Hz,
    ratio to what the template allows)."""

    source: str
    checks: list[tuple[str, float, float]]


class AntiAliasingPlot(PlotModel):
    kind: Literal["anti-aliasing"] = "anti-aliasing"
    checks: list[AntiAliasingChecks]


class WarmUpEstimate(PlotModel):
    """Switch-on to full performance, and the drift integrated over it (`timing.warm_up`)."""

    duration: float
    uncertainty: float
    integrated_drift: float
    excess_drift: float
    drift_uncertainty: float
    stabilised_bias: float
    window: float
    drift_resolution: float
    settled_in_first_window: bool
    decided_by: str


class WarmUpCycle(WarmUpEstimate):
    """The warm-up of one switch-on of one unit axis."""

    unit: str
    axis: str


class WarmUpPlot(PlotModel):
    kind: Literal["warm-up"] = "warm-up"
    cycles: list[WarmUpCycle]


class SwitchOnSeries(PlotModel):
    """The changes of the stabilised estimate over the switch-offs of one unit axis."""

    unit: str
    axis: str
    changes: list[float]


class SwitchOnPlot(PlotModel):
    kind: Literal["switch-on"] = "switch-on"
    series: list[SwitchOnSeries]


class AxisDirection(PlotModel):
    """One sensing axis as estimated in the unit frame, against its nominal."""

    unit: str
    axis: str
    phase: str | None
    misalignment_vector: list[float]
    estimated_axis: list[float]
    half_cone: float
    half_cone_uncertainty: float


class MisalignmentPlot(PlotModel):
    kind: Literal["misalignment"] = "misalignment"
    axes: list[AxisDirection]


#: The plot data of a result, told apart by `kind`.
PlotData = Annotated[
    AdevPlot
    | PsdPlot
    | ThermalPlot
    | NonLinearityPlot
    | AntiAliasingPlot
    | WarmUpPlot
    | SwitchOnPlot
    | MisalignmentPlot,
    Field(discriminator="kind"),
]
