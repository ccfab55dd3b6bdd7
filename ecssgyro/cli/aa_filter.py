"""`ecssgyro aa-filter FILTER.yaml`: check a declared anti-aliasing filter against the
template of 5.4.10.2, point by point with margins.

The YAML gives the sampling frequency Fs, the filter frequency Fr, an optional pure delay
and the filter: digital coefficients b/a at Fs, analog zeros/poles/gain, or a Butterworth
order and cut-off. Optional template entries override the example figures of the clause.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ecssgyro.core.errors import AnalysisError, Location, SpecError, UnitError, UsageError

if TYPE_CHECKING:
    from ecssgyro.analysis.frequency import (
        AnalogFilter,
        AntiAliasingCheck,
        AntiAliasingTemplate,
        DigitalFilter,
    )

EXAMPLE = """\
sampling_frequency: 1000 Hz
filter_frequency: 100 Hz
filter:
  kind: butterworth
  order: 2
  cutoff: 102 Hz"""

#: Highest filter order evaluated: far above any gyro's, far below numeric overflow.
MAX_ORDER = 20

_DB = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*dB\s*$")


class _Document:
    """The filter declaration, read by the one YAML reader, with the position of each value."""

    def __init__(self, path: Path) -> None:
        from ecssgyro.core.yaml import read_yaml  # pydantic and PyYAML: not for --help

        document = read_yaml(path)
        self.data = document.data
        self.source = document.source
        if not isinstance(self.data, dict):
            raise SpecError(
                "a filter declaration is a mapping", where=Location(str(path)), hint=EXAMPLE
            )

    def where(self, *keys: str) -> Location:
        """Location of the value at `keys`, or of the deepest parent written."""
        return self.source.where(keys)

    def error(self, message: str, *keys: str, hint: str | None = None) -> SpecError:
        return SpecError(message, where=self.where(*keys), hint=hint)

    def section(self, *keys: str) -> dict[str, Any]:
        value: Any = self.data
        for key in keys:
            value = value.get(key) if isinstance(value, dict) else None
        if value is None:
            return {}
        if not isinstance(value, dict):
            raise self.error(f"'{'.'.join(keys)}' must be a mapping", *keys)
        return value

    def quantity(self, section: dict[str, Any], keys: tuple[str, ...], dimension: str) -> float:
        from ecssgyro.core.units import si_value

        value = section.get(keys[-1])
        if value is None:
            raise self.error(f"'{'.'.join(keys)}' is missing", *keys[:-1], hint=EXAMPLE)
        try:
            return si_value(value, dimension)
        except UnitError as exc:
            raise SpecError(
                f"'{'.'.join(keys)}': {exc.message}", where=self.where(*keys), hint=exc.hint
            ) from None

    def decibels(self, section: dict[str, Any], keys: tuple[str, ...], default: float) -> float:
        value = section.get(keys[-1])
        if value is None:
            return default
        match = _DB.match(str(value))
        if match is None:
            raise self.error(
                f"'{'.'.join(keys)}': '{value}' is not a level in dB",
                *keys,
                hint="write e.g. -3 dB",
            )
        return float(match.group(1))

    def number(
        self, section: dict[str, Any], keys: tuple[str, ...], default: float | None = None
    ) -> float:
        value = section.get(keys[-1], default)
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(f"'{'.'.join(keys)}' must be a plain number", *keys)
        if not math.isfinite(value):
            raise self.error(f"'{'.'.join(keys)}' must be a finite number", *keys)
        return float(value)

    def numbers(self, section: dict[str, Any], keys: tuple[str, ...]) -> tuple[float, ...]:
        value = section.get(keys[-1])
        if not isinstance(value, list) or not value:
            raise self.error(f"'{'.'.join(keys)}' must be a non-empty list of numbers", *keys)
        if not all(isinstance(v, int | float) and not isinstance(v, bool) for v in value):
            raise self.error(f"'{'.'.join(keys)}' must hold numbers only", *keys)
        if not all(math.isfinite(v) for v in value):
            raise self.error(f"'{'.'.join(keys)}' must hold finite numbers only", *keys)
        if len(value) > MAX_ORDER + 1:
            raise self.error(
                f"'{'.'.join(keys)}' has {len(value)} coefficients; at most {MAX_ORDER + 1}",
                *keys,
                hint="an anti-aliasing filter of such an order is not a gyro's",
            )
        return tuple(float(v) for v in value)

    def roots(self, section: dict[str, Any], keys: tuple[str, ...]) -> tuple[complex, ...]:
        value = section.get(keys[-1], [])
        if not isinstance(value, list):
            raise self.error(f"'{'.'.join(keys)}' must be a list", *keys)
        out = []
        for item in value:
            try:
                if isinstance(item, list) and len(item) == 2:
                    out.append(complex(float(item[0]), float(item[1])))
                else:
                    out.append(complex(str(item).replace(" ", "").replace("i", "j")))
            except (TypeError, ValueError):
                raise self.error(
                    f"'{'.'.join(keys)}': '{item}' is not a complex number",
                    *keys,
                    hint="write -444.3+444.3j or [-444.3, 444.3]",
                ) from None
        return tuple(out)


def load_filter(path: Path) -> tuple[DigitalFilter | AnalogFilter, AntiAliasingTemplate]:
    """Read the declaration into a filter and its template (SI inside)."""
    from ecssgyro.analysis.frequency import AnalogFilter, AntiAliasingTemplate, DigitalFilter

    doc = _Document(path)
    top = doc.data
    fs = doc.quantity(top, ("sampling_frequency",), "frequency")
    fr = doc.quantity(top, ("filter_frequency",), "frequency")
    delay = doc.quantity(top, ("delay",), "time") if "delay" in top else 0.0
    spec = doc.section("filter")
    if not spec:
        raise doc.error("'filter' is missing", hint=EXAMPLE)
    kind = str(spec.get("kind", "")).lower()
    declared: DigitalFilter | AnalogFilter
    if kind == "digital":
        denominator = doc.numbers(spec, ("filter", "a"))
        if denominator[0] == 0.0:
            raise doc.error(
                "'filter.a' starts with 0: the filter's output is undefined",
                "filter",
                "a",
                hint="a[0] is the coefficient of the current output, usually 1",
            )
        declared = DigitalFilter(doc.numbers(spec, ("filter", "b")), denominator, fs, delay)
    elif kind == "analog":
        unit = str(spec.get("unit", "rad/s"))
        if unit not in ("rad/s", "Hz"):
            raise doc.error("'filter.unit' must be rad/s or Hz", "filter", "unit")
        zeros = doc.roots(spec, ("filter", "zeros"))
        poles = doc.roots(spec, ("filter", "poles"))
        if not poles:
            raise doc.error("an analog filter needs at least one pole", "filter")
        gain = doc.number(spec, ("filter", "gain"))
        if unit == "Hz":
            # Roots written in Hz are s / (2 pi); scale them and the gain to rad/s.
            scale = 2 * math.pi
            zeros = tuple(z * scale for z in zeros)
            poles = tuple(p * scale for p in poles)
            gain *= scale ** (len(poles) - len(zeros))
        declared = AnalogFilter(zeros, poles, gain, delay, f"analog zpk ({len(poles)} poles)")
    elif kind == "butterworth":
        order = spec.get("order")
        if not isinstance(order, int) or isinstance(order, bool) or not 1 <= order <= MAX_ORDER:
            raise doc.error(
                f"'filter.order' must be an integer from 1 to {MAX_ORDER}", "filter", "order"
            )
        cutoff = doc.quantity(spec, ("filter", "cutoff"), "frequency")
        declared = AnalogFilter.butterworth(order, cutoff, delay)
    else:
        raise doc.error(
            f"unknown filter kind '{spec.get('kind')}'",
            "filter",
            "kind",
            hint="use kind: digital (b, a), analog (zeros, poles, gain)"
            " or butterworth (order, cutoff)",
        )
    t = doc.section("template")
    defaults = AntiAliasingTemplate(fr, fs)
    max_phase = (
        doc.quantity(t, ("template", "max_phase"), "angle")
        if "max_phase" in t
        else defaults.max_phase
    )
    template = AntiAliasingTemplate(
        filter_frequency=fr,
        sampling_frequency=fs,
        static_gain_db=doc.decibels(t, ("template", "static_gain"), defaults.static_gain_db),
        static_gain_tolerance_db=doc.decibels(
            t, ("template", "static_gain_tolerance"), defaults.static_gain_tolerance_db
        ),
        max_phase=max_phase,
        phase_frequency_ratio=doc.number(
            t, ("template", "phase_at"), defaults.phase_frequency_ratio
        ),
        max_overshoot_db=doc.decibels(t, ("template", "max_overshoot"), defaults.max_overshoot_db),
        min_gain_at_filter_frequency_db=doc.decibels(
            t, ("template", "min_gain_at_fr"), defaults.min_gain_at_filter_frequency_db
        ),
        max_gain_at_stop_db=doc.decibels(
            t, ("template", "max_gain_at_stop"), defaults.max_gain_at_stop_db
        ),
        stop_frequency_ratio=doc.number(t, ("template", "stop_at"), defaults.stop_frequency_ratio),
    )
    return declared, template


def _shown(value: float, unit: str) -> tuple[float, str]:
    """Phases are printed in degrees, the rest as they are (no negative zero)."""
    shown = math.degrees(value) if unit == "rad" else value
    return round(shown, 9) + 0.0, "deg" if unit == "rad" else unit


def _limit_text(name: str, limit: float, unit: str, template: AntiAliasingTemplate) -> str:
    shown, u = _shown(limit, unit)
    if name == "static gain":
        return f"{shown:g} ± {template.static_gain_tolerance_db:g} {u}"
    if name == "gain at Fr":
        return f">= {shown:g} {u}"
    if name == "Fr below Fs/2":
        return f"< {shown:g} {u}"
    return f"<= {shown:g} {u}"


def as_json(check: AntiAliasingCheck, path: Path) -> dict[str, Any]:
    """The check as plain data; phases in degrees, frequencies in Hz."""
    points = []
    for p in check.points:
        value, unit = _shown(p.value, p.unit)
        limit, _ = _shown(p.limit, p.unit)
        margin, _ = _shown(p.margin, p.unit)
        points.append(
            {
                "name": p.name,
                "frequency_hz": p.frequency,
                "value": value,
                "limit": limit,
                "margin": margin,
                "unit": unit,
                "passed": p.passed,
            }
        )
    return {
        "file": str(path),
        "clause": "5.4.10.2",
        "filter": check.source,
        "sampling_frequency_hz": check.template.sampling_frequency,
        "filter_frequency_hz": check.template.filter_frequency,
        "passed": check.passed,
        "points": points,
        "notes": list(check.notes),
    }


def as_text(check: AntiAliasingCheck, path: Path) -> str:
    t = check.template
    lines = [
        f"anti-aliasing template check (5.4.10.2): {path}",
        f"filter: {check.source}; Fs = {t.sampling_frequency:g} Hz, Fr = {t.filter_frequency:g} Hz",
        "",
        f"{'point':<18} {'frequency':>12} {'value':>13} {'limit':>16} {'margin':>13}  verdict",
    ]
    for p in check.points:
        value, unit = _shown(p.value, p.unit)
        margin, _ = _shown(p.margin, p.unit)
        lines.append(
            f"{p.name:<18} {p.frequency:>9.4g} Hz {value:>9.3f} {unit:<3} "
            f"{_limit_text(p.name, p.limit, p.unit, t):>16} {margin:>+9.3f} {unit:<3}  "
            f"{'pass' if p.passed else 'FAIL'}"
        )
    failed = len(check.failed)
    lines.extend(f"note: {note}" for note in check.notes)
    lines.append("")
    lines.append(
        f"verdict: PASS (all {len(check.points)} points)"
        if check.passed
        else f"verdict: FAIL ({failed} of {len(check.points)} points: "
        + ", ".join(p.name for p in check.failed)
        + ")"
    )
    return "\n".join(lines)


def register(app: typer.Typer) -> None:
    @app.command("aa-filter")
    def aa_filter(
        filter_file: Annotated[Path, typer.Argument(help="YAML declaration of the filter.")],
        output_format: Annotated[str, typer.Option("--format", help="text or json.")] = "text",
    ) -> int:
        """Check a declared anti-aliasing filter against the template of 5.4.10.2."""
        from ecssgyro.analysis.frequency import check_declared_filter

        if output_format not in ("text", "json"):
            raise UsageError(f"unknown format '{output_format}'", hint="use --format text or json")
        declared, template = load_filter(filter_file)
        try:
            check = check_declared_filter(declared, template)
        except AnalysisError as exc:
            raise SpecError(exc.message, where=Location(str(filter_file)), hint=exc.hint) from None
        if output_format == "json":
            typer.echo(json.dumps(as_json(check, filter_file), indent=2))
        else:
            typer.echo(as_text(check, filter_file))
        return 0 if check.passed else 1
