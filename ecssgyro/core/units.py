"""The one unit registry, with angle as a dimension of its own.

pint's default registry treats the radian as dimensionless, so ``deg/h`` and ``Hz`` would
be the same dimension and an ARW limit written in ``Hz**0.5`` would pass. Here the radian
carries the base dimension ``[angle]``: angular rate, ARW (``deg/sqrt(h)``), scale factor
error (``ppm``) and misalignment (``arcsec``) all differ, and a limit in the wrong one is
caught at the boundary. Inside the package quantities are SI floats (rad, s, K).
"""

from __future__ import annotations

import contextlib
import functools
import importlib.resources
import importlib.util
import math
import re
from collections.abc import Iterator
from dataclasses import dataclass
from tokenize import TokenError
from typing import Any

from ecssgyro.core.errors import UnitError


@contextlib.contextmanager
def _dask_hidden() -> Iterator[None]:
    """pint imports `dask.base` whenever dask is installed (for dask arrays of quantities,
    which ecssgyro never makes), and with it jinja2: a tenth of a second on every command.
    Dask is here for `--scheduler` alone, so pint's look for it finds nothing."""
    real = importlib.util.find_spec

    def find_spec(name: str, package: str | None = None) -> Any:
        return None if name == "dask" else real(name, package)

    importlib.util.find_spec = find_spec
    try:
        yield
    finally:
        importlib.util.find_spec = real


with _dask_hidden():
    import pint


def _definitions() -> list[str]:
    """pint's default definitions, with the radian given the base dimension [angle]."""
    package = importlib.resources.files("pint")
    lines: list[str] = []
    for line in (package / "default_en.txt").read_text(encoding="utf-8").splitlines():
        if line.startswith("@import constants_en.txt"):
            lines.extend((package / "constants_en.txt").read_text(encoding="utf-8").splitlines())
            continue
        if line.startswith("radian = [] = rad"):
            line = "radian = [angle] = rad"
        lines.append(line)
    return lines


ureg: pint.UnitRegistry[Any] = pint.UnitRegistry(None, autoconvert_offset_to_baseunit=False)
ureg.load_definitions(_definitions())
# pint's plain base units take the gram for mass; the mks system makes SI mean kg, so that
# tesla, watt and volt come out in SI too.
ureg.default_system = "mks"
ureg.define("LSB = [data_count] = lsb")

Quantity = ureg.Quantity


@dataclass(frozen=True)
class Dimension:
    """A physical dimension the tool checks, with its SI unit and an example for hints."""

    name: str
    si_unit: str
    example: str

    @property
    def dimensionality(self) -> Any:
        return ureg.Unit(self.si_unit).dimensionality


#: Every dimension a spec, record or option can ask for; one place, used by all.
DIMENSIONS: dict[str, Dimension] = {
    d.name: d
    for d in (
        Dimension("angle", "rad", "2 arcsec"),
        Dimension("angular rate", "rad/s", "0.01 deg/h"),
        Dimension("angular random walk", "rad/s**0.5", "0.005 deg/sqrt(h)"),
        Dimension("rate random walk", "rad/s**1.5", "0.001 deg/h/sqrt(h)"),
        Dimension("rate ramp", "rad/s**2", "0.001 deg/h/h"),
        Dimension("rate PSD", "rad**2/s", "1e-4 (deg/h)**2/Hz"),
        Dimension("angular acceleration", "rad/s**2", "1 deg/s**2"),
        Dimension("time", "s", "100 s"),
        Dimension("frequency", "Hz", "10 Hz"),
        Dimension("ratio", "", "100 ppm"),
        Dimension("temperature", "K", "20 degC"),
        Dimension("temperature difference", "K", "5 delta_degC"),
        Dimension("temperature rate", "K/s", "1 delta_degC/min"),
        Dimension("acceleration", "m/s**2", "10 g0"),
        Dimension("magnetic flux density", "T", "0.1 mT"),
        Dimension("rate per temperature", "rad/s/K", "0.001 deg/h/delta_degC"),
        Dimension("rate per temperature rate", "rad/K", "0.01 deg/h/(delta_degC/min)"),
        Dimension("rate per flux density", "rad/s/T", "0.01 deg/h/mT"),
        Dimension("rate per acceleration", "rad/s/(m/s**2)", "0.01 deg/h/g0"),
        Dimension("rate per acceleration squared", "rad/s/(m/s**2)**2", "0.001 deg/h/g0**2"),
        Dimension("ratio per temperature", "1/K", "1 ppm/delta_degC"),
        Dimension("angle per temperature", "rad/K", "1 arcsec/delta_degC"),
        Dimension("radiation dose", "Gy", "100 Gy"),
        Dimension("power", "W", "10 W"),
        Dimension("voltage", "V", "28 V"),
        Dimension("mass", "kg", "1.5 kg"),
        Dimension("length", "m", "120 mm"),
        Dimension("data", "bit", "24 bit"),
        Dimension("scale factor", "rad/LSB", "0.1 arcsec/LSB"),
    )
}

_SQRT = re.compile(r"sqrt\(")
_ROOT_SIGN = re.compile(r"√\s*\(?([A-Za-z_]+)\)?")
_TEMPERATURE_ALONE = re.compile(r"^\s*(degC|°C|celsius|degree_Celsius|degF|°F|fahrenheit)\s*$")
_TEMPERATURE_IN_COMPOUND = re.compile(r"(?<![A-Za-z_])(degC|°C|degF|°F)(?![A-Za-z_])")


def _normalise_unit(unit: str) -> str:
    """Accept the spellings engineers write: sqrt(h), %, °, degC inside compound units."""
    text = unit.strip()
    text = _ROOT_SIGN.sub(lambda m: f"({m.group(1)})**0.5", text)
    # sqrt(x) -> (x)**0.5, innermost first, without regular-expression recursion.
    while True:
        match = _SQRT.search(text)
        if match is None:
            break
        depth, end = 0, None
        for i in range(match.end() - 1, len(text)):
            if text[i] == "(":
                depth += 1
            elif text[i] == ")":
                depth -= 1
                if depth == 0:
                    end = i
                    break
        if end is None:
            raise UnitError(f"unbalanced parentheses in unit '{unit}'", hint="close every sqrt(")
        text = f"{text[: match.start()]}({text[match.end() : end]})**0.5{text[end + 1 :]}"
    text = text.replace("%", " percent ").replace("°", "deg") if "°C" not in text else text
    if not _TEMPERATURE_ALONE.match(text):
        # In a compound unit a temperature is a difference: 0.01 deg/h/degC is per kelvin.
        text = _TEMPERATURE_IN_COMPOUND.sub(
            lambda m: "delta_" + m.group(1).replace("°", "deg"), text
        )
    return text


def parse_unit(unit: str) -> pint.Unit:
    """A unit from its text, or a UnitError that names the unknown part."""
    try:
        parsed = ureg.parse_units(_normalise_unit(unit))
    except (pint.errors.UndefinedUnitError, pint.errors.DefinitionSyntaxError) as exc:
        raise UnitError(
            f"unknown unit '{unit}'", hint=f"{exc}; write e.g. deg/h, arcsec, ppm"
        ) from None
    except (ValueError, TypeError, AttributeError, SyntaxError, TokenError) as exc:
        raise UnitError(f"cannot read unit '{unit}': {exc}", hint="write e.g. deg/h") from None
    return parsed


_NUMBER_THEN_UNIT = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*)$")


def parse_quantity(text: str | float | int, dimension: str) -> pint.Quantity[Any]:
    """Read ``'0.005 deg/sqrt(h)'`` and check that it has the named dimension.

    A bare number is accepted only for a ratio (then it is a plain fraction).
    """
    expected = DIMENSIONS[dimension]
    if isinstance(text, bool):
        raise UnitError(
            f"expected {_a(dimension)} with a unit, got a boolean",
            hint=f"write e.g. '{expected.example}'",
        )
    if isinstance(text, int | float):
        if not math.isfinite(float(text)):
            raise UnitError(
                f"{text} is not a finite number", hint=f"write e.g. '{expected.example}'"
            )
        if dimension == "ratio":
            return Quantity(float(text), "")
        raise UnitError(
            f"{text} has no unit; {_a(dimension)} is expected",
            hint=f"write the unit after the number, e.g. '{expected.example}'",
        )
    match = _NUMBER_THEN_UNIT.match(text)
    if match is None:
        raise UnitError(
            f"'{text}' is not a number followed by a unit",
            hint=f"write e.g. '{expected.example}'",
        )
    number, unit_text = match.groups()
    magnitude = float(number)
    if not math.isfinite(magnitude):
        raise UnitError(f"'{text}' is not a finite number", hint=f"write e.g. '{expected.example}'")
    if not unit_text and dimension != "ratio":
        raise UnitError(
            f"'{text}' has no unit; {_a(dimension)} is expected",
            hint=f"write the unit after the number, e.g. '{expected.example}'",
        )
    unit = parse_unit(unit_text) if unit_text else ureg.Unit("")
    quantity = Quantity(magnitude, unit)
    if quantity.dimensionality != expected.dimensionality:
        raise UnitError(
            f"'{text}' is {_a(describe_dimensionality(quantity))}, but {_a(dimension)} is expected",
            hint=f"write e.g. '{expected.example}'",
        )
    return quantity


def _a(noun: str) -> str:
    """The noun with its indefinite article, for error messages."""
    return f"an {noun}" if noun[:1] in "aeiou" else f"a {noun}"


def describe_dimensionality(quantity: pint.Quantity[Any]) -> str:
    """Name a quantity's dimension in the words of DIMENSIONS where one matches."""
    for dimension in DIMENSIONS.values():
        if quantity.dimensionality == dimension.dimensionality:
            return dimension.name
    return f"quantity of dimension {quantity.dimensionality}"


def to_si(quantity: pint.Quantity[Any]) -> float:
    """The magnitude in SI base units (rad, s, K, ...) as a float."""
    return float(quantity.to_base_units().magnitude)


def si_value(text: str | float | int, dimension: str) -> float:
    """Parse and convert in one step: ``si_value('15 deg/h', 'angular rate')``."""
    return to_si(parse_quantity(text, dimension))


def from_si(value: float, unit: str) -> float:
    """Express an SI float in a user's unit, for reports: ``from_si(7.29e-5, 'deg/h')``."""
    target = parse_unit(unit)
    base_units = Quantity(1.0, target).to_base_units().units
    return float(Quantity(value, base_units).to(target).magnitude)


def format_quantity(value_si: float, unit: str, digits: int = 4) -> str:
    """An SI value printed in the user's unit, e.g. ``'0.0100 deg/h'``."""
    return f"{from_si(value_si, unit):.{digits}g} {unit}"


#: Degrees per hour in rad/s, used everywhere gyro rates are printed.
DEG_PER_HOUR = math.pi / 180.0 / 3600.0


#: Dimensions measured in one unit, not a product or quotient: their units can be listed.
_LISTED_DIMENSIONS = (
    "angle",
    "time",
    "frequency",
    "ratio",
    "temperature",
    "temperature difference",
    "acceleration",
    "magnetic flux density",
    "radiation dose",
    "power",
    "voltage",
    "mass",
    "length",
    "data",
)
#: Spellings `_normalise_unit` accepts that are not names in pint's registry.
_EXTRA_SPELLINGS = {"angle": ("°",), "temperature": ("°C", "°F"), "ratio": ("%",)}
_NUMBER_PATTERN = r"[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?"
_PLAIN_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def _defined_as_written(name: str) -> bool:
    """A unit of pint's definitions, not a prefixed one the registry cached once parsed."""
    return any(prefix == "" and suffix == "" for prefix, _, suffix in ureg.parse_unit_name(name))


@functools.cache
def unit_pattern(dimension: str) -> str:
    """An ECMA-262 pattern (the JSON Schema dialect) of a number and a unit of `dimension`.

    For a dimension of single units it lists the unit names pint knows for it, with any prefix
    and a plural s after a name, so an editor flags ``5 deg`` where a time is asked; a compound
    dimension (``deg/h/sqrt(h)``) can only be required to have a unit after the number. A
    ratio may be a bare number.
    """
    if dimension not in _LISTED_DIMENSIONS:
        return rf"^\s*{_NUMBER_PATTERN}\s*[^\s0-9.].*$"
    wanted = DIMENSIONS[dimension].dimensionality
    names = set(_EXTRA_SPELLINGS.get(dimension, ()))
    for name in ureg._units:
        if not _PLAIN_NAME.match(name) or not _defined_as_written(name):
            continue
        try:
            if ureg.Unit(name).dimensionality == wanted:
                names.add(name)
        except (pint.errors.PintError, ValueError, KeyError):
            continue
    if dimension in ("temperature", "temperature difference"):
        names |= {"delta_" + name for name in ("degC", "degF", "celsius", "fahrenheit")}
    prefixes = sorted((p for p in ureg._prefixes if p and _PLAIN_NAME.match(p)), key=len)
    # A plural s only after a written-out name: 'ms' is a millisecond, not metres.
    words = "|".join(sorted((n for n in names if len(n) > 3), key=lambda n: (-len(n), n)))
    symbols = "|".join(sorted((n for n in names if len(n) <= 3), key=lambda n: (-len(n), n)))
    unit = rf"(?:{'|'.join(reversed(prefixes))})?(?:(?:{words})s?|{symbols})"
    optional = "?" if dimension == "ratio" else ""
    return rf"^\s*{_NUMBER_PATTERN}(?:\s*{unit}){optional}\s*$"
