"""Plots of the results: Allan deviation against its template (5.4.3.2a), scale factor
non-linearity against input rate (5.4.4.2.1), bias against plateau temperature (5.4.2.2.5),
drawn with matplotlib's SVG canvas (no GUI backend).

The plot data of a requirement arrive in SI (rad/s, s, fractions) and are drawn in the units
engineers read: deg/h, deg/s, ppm. The same results give the same SVG bytes: the hash salt of
the clip-path ids is fixed and no date is written. A kind of plot data this module does not
draw, or data it cannot draw, gives no figure rather than a failed report.
"""

from __future__ import annotations

import io
import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import PurePosixPath
from typing import Any

import matplotlib
from cycler import cycler
from matplotlib.figure import Figure as MplFigure

from ecssgyro.report.views import Image
from ecssgyro.verify.plot_data import AdevPlot, NonLinearityPlot, PlotData, ThermalPlot
from ecssgyro.verify.results import RequirementResult, Results

RAD_PER_S_IN_DEG_PER_H = 180.0 / math.pi * 3600.0
RAD_PER_S_IN_DEG_PER_S = 180.0 / math.pi
PPM = 1e6
KELVIN_AT_0_DEGC = 273.15

#: Fixed settings that make the SVG bytes depend on the data only.
STYLE: dict[Any, Any] = {
    "svg.hashsalt": "ecssgyro",
    "svg.fonttype": "path",
    "font.family": "DejaVu Sans",
    "font.size": 9.0,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "axes.prop_cycle": cycler(
        color=["#1f4e79", "#2e8b57", "#c27c0e", "#7b3294", "#0f7c8c", "#8c564b", "#4d4d4d"]
    ),
    "path.simplify": False,
}
TEMPLATE_COLOUR = "#c0392b"
MODEL = "fitted noise model"
_XML_PROLOGUE = re.compile(r"^.*?(?=<svg)", re.DOTALL)
_XML_COMMENT = re.compile(r"<!--.*?-->\s*", re.DOTALL)


@dataclass(frozen=True)
class Figure:
    """One plot of a requirement: an SVG image and the words around it."""

    requirement_id: str
    title: str
    caption: str
    image: Image

    @property
    def requirement_ids(self) -> tuple[str, ...]:
        """The requirements the figure belongs to (one plot can serve several)."""
        return tuple(self.requirement_id.split(", "))

    @property
    def anchor(self) -> str:
        """The HTML id of the figure: its image name without the suffix."""
        return self.image.name.rsplit(".", 1)[0]

    @property
    def svg(self) -> str:
        """The SVG element alone, ready to sit inline in HTML (no XML prologue, no comments)."""
        text = self.image.data.decode("utf-8")
        return _XML_COMMENT.sub("", _XML_PROLOGUE.sub("", text, count=1))


def plain_label(text: str) -> str:
    """Text drawn as is: no mathtext from ``$``, no legend entry hidden by a leading ``_``."""
    text = text.replace("$", r"\$")
    return f" {text}" if text.startswith("_") else text


def common_decimals(values: Sequence[float], significant: int = 3) -> int:
    """Decimals that give the largest value `significant` digits, for printing a column of
    values alike (0.000237, -0.000002) instead of each in its own e-notation (-2.33e-06)."""
    largest = max((abs(v) for v in values if math.isfinite(v)), default=0.0)
    if largest == 0.0:
        return 0
    return max(0, significant - 1 - math.floor(math.log10(largest)))


def _svg_bytes(figure: MplFigure) -> bytes:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="svg", metadata={"Date": None, "Creator": None})
    return buffer.getvalue()


def _record_label(unit: str, file: str) -> str:
    return plain_label(f"{unit} {PurePosixPath(file).stem}")


def _deg_h(values: Sequence[float]) -> list[float]:
    return [v * RAD_PER_S_IN_DEG_PER_H for v in values]


def adev_figure(plot: AdevPlot, limit: float | None = None, model_label: str = MODEL) -> MplFigure:
    """ADEV of each record with its confidence band and fitted model, and the template."""
    figure = MplFigure(figsize=(7.0, 4.2), dpi=100)
    axes = figure.add_subplot()
    for curve in plot.curves:
        tau = curve.tau
        (line,) = axes.plot(
            tau, _deg_h(curve.adev), lw=1.2, label=_record_label(curve.unit, curve.file)
        )
        colour = line.get_color()
        if curve.low and curve.high:
            axes.fill_between(
                tau, _deg_h(curve.low), _deg_h(curve.high), color=colour, alpha=0.15, lw=0
            )
        if curve.model:
            axes.plot(tau, _deg_h(curve.model), lw=0.9, ls="--", color=colour)
    if plot.template_tau:
        template = _deg_h(plot.template_adev)
        axes.plot(
            plot.template_tau,
            template,
            color=TEMPLATE_COLOUR,
            lw=2.0,
            marker="o",
            ms=4,
            label="template (limit)",
        )
    if any(curve.model for curve in plot.curves):
        axes.plot([], [], color="#555555", ls="--", lw=0.9, label=model_label)
    if any(curve.low for curve in plot.curves):
        axes.fill_between([], [], [], color="#555555", alpha=0.15, lw=0, label="confidence band")
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("averaging time τ [s]")
    axes.set_ylabel("Allan deviation [deg/h]")
    axes.grid(True, which="minor", alpha=0.15)
    axes.legend(fontsize=7, loc="best", ncols=2)
    figure.tight_layout()
    return figure


def non_linearity_figure(plot: NonLinearityPlot, limit: float | None = None) -> MplFigure:
    """Scale factor non-linearity of each unit and axis against the input rate, with the limit."""
    figure = MplFigure(figsize=(7.0, 3.6), dpi=100)
    axes = figure.add_subplot()
    for series in plot.series:
        points = sorted(zip(series.rates, series.non_linearity, strict=True))
        axes.plot(
            [rate * RAD_PER_S_IN_DEG_PER_S for rate, _ in points],
            [value * PPM for _, value in points],
            marker="o",
            ms=4,
            lw=1.0,
            label=plain_label(f"{series.unit} {series.axis}"),
        )
    if limit is not None:
        axes.axhline(limit * PPM, color=TEMPLATE_COLOUR, lw=1.6, label="limit")
        axes.axhline(-limit * PPM, color=TEMPLATE_COLOUR, lw=1.6)
    axes.axhline(0.0, color="#333333", lw=0.6)
    axes.set_xlabel("input rate [deg/s]")
    axes.set_ylabel("non-linearity [ppm]")
    axes.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    figure.tight_layout()
    return figure


def thermal_figure(plot: ThermalPlot, limit: float | None = None) -> MplFigure:
    """Bias of each temperature plateau (with its uncertainty) and the fitted slope (5.4.2.2.5)."""
    figure = MplFigure(figsize=(7.0, 3.6), dpi=100)
    axes = figure.add_subplot()
    decimals = common_decimals(_deg_h([series.slope for series in plot.series]))
    for series in plot.series:
        plateaus = series.plateaus
        temperatures = [p.temperature - KELVIN_AT_0_DEGC for p in plateaus]
        biases = _deg_h([p.bias for p in plateaus])
        errors = _deg_h([p.uncertainty for p in plateaus])
        slope = series.slope * RAD_PER_S_IN_DEG_PER_H
        container = axes.errorbar(
            temperatures,
            biases,
            yerr=errors,
            fmt="o",
            ms=4,
            capsize=2,
            label=plain_label(f"{series.unit} {series.axis}: {slope:+.{decimals}f} deg/h/degC"),
        )
        colour = container.lines[0].get_color()
        centre_t = sum(temperatures) / len(temperatures)
        centre_b = sum(biases) / len(biases)
        ends = [min(temperatures), max(temperatures)]
        axes.plot(ends, [centre_b + slope * (t - centre_t) for t in ends], color=colour, lw=1.0)
    axes.set_xlabel("plateau temperature [degC]")
    axes.set_ylabel("bias [deg/h]")
    axes.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    figure.tight_layout()
    return figure


ADEV_CAPTION = (
    "Allan deviation of each record (solid) with its confidence band (shaded) and fitted "
    "noise model (dashed), against the template (red)."
)
THERMAL_CAPTION = (
    "Bias of each temperature plateau with its standard uncertainty, and the fitted "
    "slope (the line) of each unit and axis."
)
NON_LINEARITY_CAPTION = "Scale factor non-linearity of each unit and axis against the input rate."


def _drawing(
    plot: PlotData, limit: float | None, model_label: str
) -> tuple[Callable[[], MplFigure], str] | None:
    """How to draw the plot data, and the caption; None for a kind this module does not draw
    or data without a single point."""
    if isinstance(plot, AdevPlot) and any(curve.tau for curve in plot.curves):
        return (lambda: adev_figure(plot, limit, model_label)), ADEV_CAPTION
    if isinstance(plot, ThermalPlot) and any(series.plateaus for series in plot.series):
        return (lambda: thermal_figure(plot, limit)), THERMAL_CAPTION
    if isinstance(plot, NonLinearityPlot) and any(series.rates for series in plot.series):
        return (lambda: non_linearity_figure(plot, limit)), NON_LINEARITY_CAPTION
    return None


def figure_from_plot(
    plot: PlotData | None,
    identifier: str,
    title: str,
    limit: float | None = None,
    *,
    caption: str | None = None,
    model_label: str = MODEL,
) -> Figure | None:
    """The figure of plot data, or None when this module does not draw its kind or cannot
    draw the data (an empty series).

    `limit` (SI) draws the limit lines of a non-linearity plot; `caption` replaces the kind's
    own and `model_label` names the dashed model curves of an ADEV plot.
    """
    drawing = None if plot is None else _drawing(plot, limit, model_label)
    if drawing is None:
        return None
    draw, words = drawing
    with matplotlib.rc_context(STYLE):
        try:
            figure = draw()
        except (ValueError, ZeroDivisionError):  # nothing to draw: a series without points
            return None
        data = _svg_bytes(figure)
    if limit is not None:
        words += " The red lines are the limit."
    return Figure(
        requirement_id=identifier,
        title=title,
        caption=caption or words,
        image=Image(
            name=f"plot-{_file_safe(identifier)}.svg", media_type="image/svg+xml", data=data
        ),
    )


def _limit_of(result: RequirementResult) -> float | None:
    """The limit a plot can draw: the non-linearity bound, the only one in the plot's units."""
    return result.limit_si if result.metric == "scale-factor.non-linearity" else None


def figure_of(result: RequirementResult) -> Figure | None:
    """The figure of one requirement, or None when it has no plot this module can draw."""
    return figure_from_plot(result.plot, result.id, result.title, _limit_of(result))


def _file_safe(text: str) -> str:
    """A file name part made of the id's letters and digits (the id comes from the spec)."""
    return re.sub(r"[^A-Za-z0-9_.-]", "_", text)[:80]


def figures_of(results: Results) -> tuple[Figure, ...]:
    """One figure per distinct plot, in the results' order.

    Requirements verified from the same analysis carry the same plot data (the scale factor
    fit gives the initial value and the non-linearity): they share one figure, named after
    all of them, that draws the limit of the one that has a limit in its units.
    """
    groups: dict[str, list[RequirementResult]] = {}
    for result in results.requirements:
        if result.plot is not None:
            key = result.plot.model_dump_json()
            groups.setdefault(key, []).append(result)
    figures: list[Figure] = []
    for members in groups.values():
        with_limit = next((m for m in members if _limit_of(m) is not None), members[0])
        identifier = ", ".join(m.id for m in members)
        figure = figure_from_plot(
            with_limit.plot, identifier, with_limit.title, _limit_of(with_limit)
        )
        if figure is None:
            continue
        name = f"plot-{len(figures) + 1}-{_file_safe(members[0].id)}.svg"
        image = Image(name=name, media_type=figure.image.media_type, data=figure.image.data)
        figures.append(Figure(figure.requirement_id, figure.title, figure.caption, image))
    return tuple(figures)
