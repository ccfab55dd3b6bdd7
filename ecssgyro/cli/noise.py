"""``ecssgyro noise RECORD``: Allan deviation, noise coefficients and template check (5.4.3).

Thin: reads the record, calls `ecssgyro.analysis.noise_analysis.analyse_noise`, prints the
result in deg/h-family units (text or JSON) and draws the plot. Exit code 1 when an ADEV
template is given and the record fails it.
"""

from __future__ import annotations

import io
import json
import math
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ecssgyro.analysis.tau_grid import TauGrid
from ecssgyro.cli._output import check_writable
from ecssgyro.cli._progress import Progress
from ecssgyro.core.errors import UsageError
from ecssgyro.core.files import write_atomically

if TYPE_CHECKING:
    import numpy as np

    from ecssgyro.analysis.noise_analysis import NoiseAnalysis
    from ecssgyro.analysis.noise_fit import TemplateCheck
    from ecssgyro.data.record import Record

#: Report units of the deviation and of each coefficient (deg/h family; Q in arcsec).
RATE_UNIT = "deg/h"
COEFFICIENT_UNITS = {
    "Q": "arcsec",
    "N": "deg/h**0.5",
    "B": "deg/h",
    "K": "deg/h**1.5",
    "R": "deg/h**2",
}
_TERM_NAMES = {
    "Q": "angle quantisation / white angle",
    "N": "angular random walk",
    "B": "bias instability (flicker)",
    "K": "rate random walk",
    "R": "rate ramp",
}
_PRINTED_UNITS = {"N": "deg/sqrt(h)", "K": "deg/h/sqrt(h)", "R": "deg/h/h"}
_PROGRESS_FROM = 1_000_000
_ALL_TAUS_UP_TO = 200_000


def parse_template(
    text: str,
) -> tuple[np.ndarray[Any, np.dtype[np.float64]], np.ndarray[Any, np.dtype[np.float64]]]:
    """``'1s=0.1deg/h, 100s=0.01deg/h'`` -> tau (s) and maximum ADEV (rad/s) arrays."""
    import numpy as np

    from ecssgyro.core.units import si_value

    taus: list[float] = []
    limits: list[float] = []
    for item in text.split(","):
        if "=" not in item:
            raise UsageError(
                f"template point '{item.strip()}' is not tau=adev",
                hint="write e.g. --adev-template '1s=0.1deg/h,100s=0.01deg/h'",
            )
        tau_text, limit_text = item.split("=", 1)
        taus.append(si_value(tau_text.strip(), "time"))
        limits.append(si_value(limit_text.strip(), "angular rate"))
    if len(taus) < 2:
        raise UsageError("an ADEV template needs at least two points", hint="give tau=adev pairs")
    order = np.argsort(taus)
    return np.asarray(taus, dtype=np.float64)[order], np.asarray(limits, dtype=np.float64)[order]


def _coefficient_json(analysis: NoiseAnalysis) -> dict[str, Any]:
    from ecssgyro.analysis.noise_fit import TERMS
    from ecssgyro.core.units import from_si

    out: dict[str, Any] = {}
    for name in TERMS:
        c = analysis.model.coefficients[name]
        unit = COEFFICIENT_UNITS[name]
        out[name] = {
            "value": from_si(c.value, unit),
            "unit": unit,
            "low": from_si(c.low, unit),
            "high": from_si(c.high, unit),
            "observable": c.observable,
        }
    return out


def _as_json(analysis: NoiseAnalysis, check: TemplateCheck | None) -> str:
    from ecssgyro.core.units import from_si

    scale = from_si(1.0, RATE_UNIT)
    document: dict[str, Any] = {
        "tau_s": analysis.adev.tau.tolist(),
        "adev": (analysis.adev.deviation * scale).tolist(),
        "adev_low": (analysis.band.low * scale).tolist(),
        "adev_high": (analysis.band.high * scale).tolist(),
        "unit": RATE_UNIT,
        "coefficients": _coefficient_json(analysis),
    }
    if check is not None:
        document["template"] = {
            "verdict": str(check.verdict),
            "tau_s": check.x.tolist(),
            "limit": (check.limit * scale).tolist(),
            "verdicts": [str(v) for v in check.verdicts],
        }
    return json.dumps(document, indent=2)


def _digits_to_separate(*values: float) -> int:
    """Significant digits (4 to 8) that print distinct values as distinct numbers."""
    for digits in range(4, 9):
        if len({f"{v:.{digits}g}" for v in values}) == len(set(values)):
            return digits
    return 8


def _stretch_note(analysis: NoiseAnalysis) -> str:
    last = analysis.first_sample + analysis.samples - 1
    return (
        f"note        samples {analysis.first_sample}..{last} analysed, the longest run of"
        f" valid samples ({analysis.left_out} samples left out, none bridged)"
    )


def _coefficient_row(label: str, value: str, interval: str, slope: str, unit: str) -> str:
    return f"  {label:<36} {value:>12}  {interval:<29} {slope:>12}  {unit}"


def _as_text(record: Record, analysis: NoiseAnalysis, check: TemplateCheck | None) -> str:
    from ecssgyro.analysis.noise_fit import TERMS, Verdict
    from ecssgyro.core.units import from_si

    adev, model, band = analysis.adev, analysis.model, analysis.band
    scale = from_si(1.0, RATE_UNIT)
    source = "fitted model" if analysis.noise_identification == "model" else "lag-1 autocorrelation"
    lines = [
        f"record      {record.source}  (column {record.column}, {record.kind.value})",
        f"samples     {record.size} at {record.sample_rate:.6g} Hz, T = {record.duration:.6g} s",
        f"analysis    overlapping Allan deviation, {adev.tau.size} taus "
        f"from {adev.tau[0]:.4g} s to {adev.tau[-1]:.4g} s",
        f"confidence  {100 * band.level:.1f} % chi-square intervals, Greenhall-Riley EDF, "
        f"noise type from the {source}",
        *([_stretch_note(analysis)] if analysis.left_out else []),
        "",
        "Noise coefficients (weighted non-negative fit over "
        f"{model.tau_min:.4g}..{model.tau_max:.4g} s)",
        _coefficient_row("term", "value", "interval", "slope method", "unit"),
    ]
    for name in TERMS:
        c = model.coefficients[name]
        unit = COEFFICIENT_UNITS[name]
        printed = _PRINTED_UNITS.get(name, unit)
        slope = "-" if c.slope_value is None else f"{from_si(c.slope_value, unit):.4g}"
        label = f"{name}  {_TERM_NAMES[name]}"
        if c.observable:
            low, mid, high = (from_si(v, unit) for v in (c.low, c.value, c.high))
            digits = _digits_to_separate(low, mid, high)
            interval = f"[{low:.{digits}g}, {high:.{digits}g}]"
            value = f"{mid:.{digits}g}"
        else:
            interval = "(not observable: upper bound)"
            value = f"< {from_si(c.high, unit):.4g}"
        lines.append(_coefficient_row(label, value, interval, slope, printed))
    lines += ["", f"Allan deviation ({RATE_UNIT})"]
    lines.append("  " + " ".join(f"{h:>12}" for h in ("tau [s]", "ADEV", "low", "high", "model")))
    fitted = model.allan_deviation(adev.tau)
    for i in range(adev.tau.size):
        row = (adev.deviation[i], band.low[i], band.high[i], fitted[i])
        lines.append(f"  {adev.tau[i]:>12.5g} " + " ".join(f"{v * scale:>12.5g}" for v in row))
    if check is not None:
        failed = [
            f"{t:.4g} s" for t, v in zip(check.x, check.verdicts, strict=True) if v is Verdict.FAIL
        ]
        open_points = sum(v is Verdict.INCONCLUSIVE for v in check.verdicts)
        lines += [
            "",
            f"ADEV template: {check.verdict.value.upper()} over {check.x.size} taus"
            + (f"; above the template at {', '.join(failed)}" if failed else "")
            + (f"; {open_points} taus inconclusive at this confidence" if open_points else ""),
        ]
    return "\n".join(lines)


def plot_noise(
    analysis: NoiseAnalysis,
    path: Path,
    template: tuple[np.ndarray[Any, np.dtype[np.float64]], np.ndarray[Any, np.dtype[np.float64]]]
    | None,
    title: str,
    *,
    replace: bool = False,
) -> None:
    """Log-log ADEV with its band, the fitted model, each term's asymptote and the template."""
    import matplotlib
    import numpy as np

    from ecssgyro.analysis.noise_fit import TERMS
    from ecssgyro.core.units import from_si

    matplotlib.use("Agg")
    from matplotlib import pyplot

    adev, band, model = analysis.adev, analysis.band, analysis.model
    scale = from_si(1.0, RATE_UNIT)
    figure, axes = pyplot.subplots(figsize=(8.0, 5.5), dpi=110)
    axes.fill_between(
        adev.tau,
        band.low * scale,
        band.high * scale,
        color="tab:blue",
        alpha=0.2,
        label=f"{100 * band.level:.1f} % interval",
    )
    axes.loglog(
        adev.tau,
        adev.deviation * scale,
        "o-",
        color="tab:blue",
        markersize=3,
        label="overlapping ADEV",
    )
    axes.loglog(
        adev.tau,
        model.allan_deviation(adev.tau) * scale,
        "-",
        color="black",
        linewidth=1.2,
        label="fitted model",
    )
    styles = {
        "Q": "tab:purple",
        "N": "tab:green",
        "B": "tab:orange",
        "K": "tab:red",
        "R": "tab:brown",
    }
    low_limit = float(np.min(band.low)) * scale / 3.0
    for name in TERMS:
        c = model.coefficients[name]
        if not c.observable:
            continue
        asymptote = model.term_deviation(name, adev.tau) * scale
        unit = COEFFICIENT_UNITS[name]
        axes.loglog(
            adev.tau,
            np.where(asymptote > low_limit, asymptote, np.nan),
            "--",
            color=styles[name],
            linewidth=1.0,
            label=f"{name} = {from_si(c.value, unit):.3g} {_PRINTED_UNITS.get(name, unit)}",
        )
    if template is not None:
        axes.loglog(
            template[0],
            template[1] * scale,
            "s-",
            color="tab:red",
            linewidth=1.5,
            label="ADEV template",
        )
    axes.set_xlabel("averaging time tau [s]")
    axes.set_ylabel(f"Allan deviation [{RATE_UNIT}]")
    axes.set_title(title)
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=8)
    top = float(np.max(band.high)) * scale
    axes.set_ylim(low_limit, top * 3.0 if math.isfinite(top) else None)
    figure.tight_layout()
    image = io.BytesIO()
    figure.savefig(image, format=path.suffix.lower().lstrip("."))
    pyplot.close(figure)
    write_atomically(path, image.getvalue(), replace=replace)


def noise(
    record_path: Annotated[
        Path, typer.Argument(metavar="RECORD", help="Test record: .csv, .npy, .npz or .h5.")
    ],
    column: Annotated[str | None, typer.Option("--column", help="Output column.")] = None,
    sample_rate: Annotated[
        str | None, typer.Option("--sample-rate", help="Sample rate, e.g. 1000Hz.")
    ] = None,
    unit: Annotated[str | None, typer.Option("--unit", help="Output unit, e.g. deg/h.")] = None,
    taus: Annotated[TauGrid, typer.Option("--taus", help="Tau grid.")] = TauGrid.DENSE,
    per_decade: Annotated[
        int, typer.Option("--per-decade", min=1, help="Points per decade (dense grid).")
    ] = 10,
    max_tau: Annotated[
        str | None, typer.Option("--max-tau", help="Longest tau, e.g. 3600s (default T/9).")
    ] = None,
    fit_min: Annotated[
        str | None,
        typer.Option(
            "--fit-min",
            help="Shortest tau of the fit, e.g. 0.1s (default: 10 samples for a rate output).",
        ),
    ] = None,
    fit_max: Annotated[
        str | None, typer.Option("--fit-max", help="Longest tau of the fit, e.g. 1000s.")
    ] = None,
    confidence: Annotated[
        str, typer.Option("--confidence", help="Confidence level (5.4.3.1a).")
    ] = "68.3%",
    noise_id: Annotated[
        str, typer.Option("--noise-id", help="Noise type for the EDF: model or lag1.")
    ] = "model",
    adev_template: Annotated[
        str | None,
        typer.Option("--adev-template", help="ADEV template, e.g. '1s=0.1deg/h,1000s=0.01deg/h'."),
    ] = None,
    awn_at: Annotated[
        str | None, typer.Option("--awn-at", help="Report AWN at this sampling rate, e.g. 10Hz.")
    ] = None,
    output_format: Annotated[str, typer.Option("--format", help="text or json.")] = "text",
    plot: Annotated[
        Path | None, typer.Option("--plot", help="Write the plot to FILE.png or FILE.svg.")
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing plot.")] = False,
) -> int:
    """Allan deviation, Q N B K R with intervals, and an optional ADEV template check (5.4.3)."""
    from ecssgyro.analysis.noise_analysis import analyse_noise
    from ecssgyro.analysis.noise_fit import Verdict, check_adev_template
    from ecssgyro.core.units import from_si, si_value
    from ecssgyro.data.readers import read_record

    if output_format not in ("text", "json"):
        raise UsageError(
            f"unknown format '{output_format}'", hint="use --format text or --format json"
        )
    if noise_id not in ("model", "lag1"):
        raise UsageError(f"unknown noise identification '{noise_id}'", hint="use model or lag1")
    if plot is not None and plot.suffix.lower() not in (".png", ".svg"):
        raise UsageError(f"cannot write a plot to '{plot}'", hint="name it FILE.png or FILE.svg")
    if plot is not None:
        check_writable(plot, force, inputs=(record_path,))
    level = si_value(confidence, "ratio")
    if not 0.0 < level < 1.0:
        raise UsageError(
            f"confidence {confidence} is not between 0 and 100 %", hint="e.g. --confidence 95%"
        )
    template = parse_template(adev_template) if adev_template else None
    awn_rate = si_value(awn_at, "frequency") if awn_at else None
    record = read_record(record_path, column=column, sample_rate=sample_rate, unit=unit)
    if taus is TauGrid.ALL and record.size > _ALL_TAUS_UP_TO:
        raise UsageError(
            f"--taus all on {record.size} samples means up to {record.size // 9} averaging"
            " times, each a pass over the whole record",
            hint="use --taus dense (add --per-decade 50 for a finer curve)",
        )
    progress = (
        Progress(sys.stderr, "Allan deviation", "taus") if record.size >= _PROGRESS_FROM else None
    )
    analysis = analyse_noise(
        record,
        grid=taus,
        per_decade=per_decade,
        max_tau=si_value(max_tau, "time") if max_tau else None,
        fit_range=(
            si_value(fit_min, "time") if fit_min else None,
            si_value(fit_max, "time") if fit_max else None,
        ),
        level=level,
        noise_identification=noise_id,
        progress=progress,
        workers=_usable_cores(),
    )
    check = (
        check_adev_template(analysis.adev, analysis.band, *template)
        if template is not None
        else None
    )
    if output_format == "json":
        if analysis.left_out:
            typer.echo(_stretch_note(analysis).replace("note        ", "note: "), err=True)
        text = _as_json(analysis, check)
        if awn_rate is not None:
            document = json.loads(text)
            awn = analysis.model.angular_white_noise(awn_rate)
            document["coefficients"]["AWN"] = {
                "value": from_si(awn.value, "arcsec"),
                "unit": "arcsec",
                "low": from_si(awn.low, "arcsec"),
                "high": from_si(awn.high, "arcsec"),
                "observable": awn.observable,
                "sampling_frequency_hz": awn_rate,
            }
            text = json.dumps(document, indent=2)
        typer.echo(text)
    else:
        text = _as_text(record, analysis, check)
        if awn_rate is not None:
            awn = analysis.model.angular_white_noise(awn_rate)
            value = from_si(awn.value, "arcsec")
            text += (
                f"\n\nAWN at {awn_rate:g} Hz: {'' if awn.observable else '< '}{value:.4g} arcsec"
            )
        typer.echo(text)
    if plot is not None:
        plot_noise(analysis, plot, template, f"{record_path.name} ({record.column})", replace=force)
    return 1 if check is not None and check.verdict is Verdict.FAIL else 0


def _usable_cores() -> int:
    """The cores this process may run on: one record on its own gets all of them."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def register(app: typer.Typer) -> None:
    app.command(name="noise")(noise)
