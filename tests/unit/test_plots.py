"""Plots of the results: drawn in the units engineers read, deterministic, never markup."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from ecssgyro.core.errors import UsageError
from ecssgyro.core.units import from_si
from ecssgyro.report.plots import (
    adev_figure,
    figure_from_plot,
    figure_of,
    figures_of,
    non_linearity_figure,
    plain_label,
    thermal_figure,
)
from ecssgyro.verify.plot_data import AdevPlot, NonLinearityPlot, PlotData, ThermalPlot
from ecssgyro.verify.results import RequirementResult, read_results
from tests.unit.matrix_helpers import EMPTY_ADEV_PLOT, SCRIPT, UNDRAWN_PLOT, make_results


def _result(identifier: str, hostile: bool = False) -> RequirementResult:
    return make_results(hostile).requirement(identifier)


def test_adev_is_drawn_in_deg_per_h_against_the_template() -> None:
    result = _result("R-ARW")
    assert result.plot is not None
    figure = adev_figure(result.plot)
    axes = figure.axes[0]
    lines = {line.get_label(): line for line in axes.get_lines()}
    template = lines["template (limit)"]
    assert isinstance(result.plot, AdevPlot)
    expected = [from_si(v, "deg/h") for v in result.plot.template_adev]
    assert list(template.get_ydata()) == pytest.approx(expected)
    curve = next(line for label, line in lines.items() if "static_X" in label)
    first = from_si(result.plot.curves[0].adev[0], "deg/h")
    assert curve.get_ydata()[0] == pytest.approx(first)
    assert axes.get_xscale() == "log" and axes.get_yscale() == "log"


def test_non_linearity_in_ppm_against_deg_per_s_with_the_limit() -> None:
    result = _result("R-NL")
    assert isinstance(result.plot, NonLinearityPlot)
    axes = non_linearity_figure(result.plot, result.limit_si).axes[0]
    series = next(line for line in axes.get_lines() if line.get_label() == "SN-1 Z")
    rates = sorted(result.plot.series[0].rates)
    assert list(series.get_xdata()) == pytest.approx([from_si(r, "deg/s") for r in rates])
    assert max(abs(v) for v in series.get_ydata()) == pytest.approx(4.0)
    limits = [line for line in axes.get_lines() if line.get_label() == "limit"]
    assert limits and limits[0].get_ydata()[0] == pytest.approx(3.0)


def test_same_results_give_the_same_svg_bytes() -> None:
    first = figure_of(_result("R-ARW"))
    second = figure_of(_result("R-ARW"))
    assert first is not None and second is not None
    assert first.image.data == second.image.data
    assert b"<dc:date>" not in first.image.data


def test_hostile_unit_names_are_not_markup_in_the_svg() -> None:
    figure = figure_of(_result("R-ARW", hostile=True))
    assert figure is not None
    assert SCRIPT.encode() not in figure.image.data
    assert "<script" not in figure.svg
    assert figure.svg.startswith("<svg")


@pytest.mark.parametrize("plot", [UNDRAWN_PLOT, EMPTY_ADEV_PLOT, None])
def test_undrawn_kinds_and_plots_without_points_give_no_figure(plot: PlotData | None) -> None:
    result = _result("R-ARW").model_copy(update={"plot": plot})
    assert figure_of(result) is None


@pytest.mark.parametrize(
    ("plot", "place"),
    [
        ({"kind": "sky"}, "plot"),
        ({"kind": "adev", "curves": "nonsense"}, "plot.adev"),
        ({"no": "kind"}, "plot"),
    ],
)
def test_results_with_broken_plot_data_are_refused_saying_where(
    tmp_path: Path, plot: dict[str, Any], place: str
) -> None:
    document = json.loads(make_results().model_dump_json())
    document["requirements"][0]["plot"] = plot
    path = tmp_path / "results.json"
    path.write_text(json.dumps(document), encoding="utf-8")
    with pytest.raises(
        UsageError, match=rf"not an ecssgyro results file \(requirements\.0\.{place}"
    ):
        read_results(path)


def test_labels_are_not_mathtext() -> None:
    assert plain_label("$x^2$") == r"\$x^2\$"
    assert plain_label("_hidden") == " _hidden"


def test_requirements_sharing_one_analysis_share_one_figure() -> None:
    """The SF fit gives both the initial value and the non-linearity: one figure, one limit."""
    results = make_results()
    non_linearity = results.requirement("R-NL")
    initial = non_linearity.model_copy(
        update={"id": "R-SF0", "metric": "scale-factor.compensated", "limit_si": 1e-4}
    )
    shared = results.model_copy(update={"requirements": [initial, *results.requirements]})
    figures = figures_of(shared)
    assert [f.requirement_id for f in figures] == ["R-SF0, R-NL", "R-ARW"]
    assert "limit" in figures[0].caption
    assert len({f.image.name for f in figures}) == len(figures)
    assert "limit" not in (figure_of(initial) or figures[1]).caption


def test_thermal_plot_in_degc_and_deg_per_h_with_the_slope() -> None:
    deg_h = from_si(1.0, "deg/h")  # deg/h per rad/s
    slope = 0.01 / deg_h  # 0.01 deg/h per K, in SI
    plateaus = [
        {
            "temperature": 273.15 + t,
            "bias": (0.02 + 0.01 * t) / deg_h,
            "uncertainty": 1e-9,
            "start": 0.0,
            "end": 1.0,
        }
        for t in (0.0, 20.0, 40.0)
    ]
    plot = ThermalPlot.model_validate(
        {
            "kind": "thermal",
            "series": [{"unit": "SN-1", "axis": "X", "slope": slope, "plateaus": plateaus}],
        }
    )
    axes = thermal_figure(plot).axes[0]
    fitted = next(line for line in axes.get_lines() if len(line.get_xdata()) == 2)
    assert list(fitted.get_xdata()) == pytest.approx([0.0, 40.0])
    assert list(fitted.get_ydata()) == pytest.approx([0.02, 0.42])
    figure = figure_from_plot(plot, "R-T", "bias thermal")
    assert figure is not None and "slope" in figure.caption
