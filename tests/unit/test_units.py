"""The unit registry: angle is a dimension, gyro units convert to SI by hand-computed values."""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from ecssgyro.core.errors import UnitError
from ecssgyro.core.units import (
    DIMENSIONS,
    format_quantity,
    from_si,
    parse_quantity,
    si_value,
    unit_pattern,
)

DEG = math.pi / 180


@pytest.mark.parametrize(
    ("text", "dimension", "expected"),
    [
        ("15 deg/h", "angular rate", 15 * DEG / 3600),
        ("0.005 deg/sqrt(h)", "angular random walk", 0.005 * DEG / 60),
        ("0.005 deg/√h", "angular random walk", 0.005 * DEG / 60),
        ("0.001 deg/h/sqrt(h)", "rate random walk", 0.001 * DEG / 3600 / 60),
        ("2 arcsec", "angle", 2 * DEG / 3600),
        ("1 mrad", "angle", 1e-3),
        ("100 ppm", "ratio", 1e-4),
        ("5 %", "ratio", 0.05),
        ("0.25", "ratio", 0.25),
        ("20 degC", "temperature", 293.15),
        ("1 degC/min", "temperature rate", 1 / 60),
        ("0.01 deg/h/degC", "rate per temperature", 0.01 * DEG / 3600),
        ("0.04 (deg/h)**2/Hz", "rate PSD", 0.04 * (DEG / 3600) ** 2),
        ("10 g0", "acceleration", 98.0665),
        ("15.5 year", "time", 15.5 * 365.25 * 86400),
    ],
)
def test_gyro_units_convert_to_si(text: str, dimension: str, expected: float) -> None:
    assert si_value(text, dimension) == pytest.approx(expected, rel=1e-12)


def test_frequency_and_rate_are_different_dimensions() -> None:
    with pytest.raises(UnitError, match="is a frequency, but an angular rate is expected"):
        parse_quantity("10 Hz", "angular rate")


def test_arw_written_as_a_rate_names_the_expected_dimension_and_an_example() -> None:
    with pytest.raises(UnitError) as caught:
        parse_quantity("0.005 deg/h", "angular random walk")
    assert "angular rate" in caught.value.message
    assert caught.value.hint == "write e.g. '0.005 deg/sqrt(h)'"


@pytest.mark.parametrize("text", ["12", "1 furlong", "1 florps", "deg/h", "1e999 deg", "nan deg"])
def test_bad_quantities_are_unit_errors(text: str) -> None:
    with pytest.raises(UnitError):
        parse_quantity(text, "angle")


def test_from_si_round_trips_including_offset_temperatures() -> None:
    assert from_si(si_value("0.01 deg/h", "angular rate"), "deg/h") == pytest.approx(0.01)
    assert from_si(293.15, "degC") == pytest.approx(20.0)
    assert format_quantity(7.292115e-5, "deg/h") == "15.04 deg/h"


def test_every_dimension_example_parses_as_its_dimension() -> None:
    for dimension in DIMENSIONS.values():
        parse_quantity(dimension.example, dimension.name)


@pytest.mark.parametrize(
    ("text", "dimension", "expected"),
    [
        ("1.5 kg", "mass", 1.5),
        ("1 mT", "magnetic flux density", 1e-3),
        ("10 W", "power", 10.0),
        ("28 V", "voltage", 28.0),
        ("55 g", "mass", 0.055),
    ],
)
def test_mass_derived_units_are_si_in_kilograms(text: str, dimension: str, expected: float) -> None:
    assert si_value(text, dimension) == pytest.approx(expected, rel=1e-12)


def test_unit_patterns_accept_each_dimensions_example_and_a_bare_number_only_as_a_ratio() -> None:
    for name, dimension in DIMENSIONS.items():
        pattern = re.compile(unit_pattern(name))
        assert pattern.match(dimension.example), (name, dimension.example)
        assert bool(pattern.match("12.5")) == (name == "ratio"), name
        assert not pattern.match("deg/h"), name


@pytest.mark.parametrize(
    "name", ["angle", "time", "frequency", "temperature", "acceleration", "voltage", "length"]
)
def test_unit_patterns_of_single_units_refuse_another_dimension(name: str) -> None:
    pattern = re.compile(unit_pattern(name))
    for other in DIMENSIONS.values():
        if other.dimensionality != DIMENSIONS[name].dimensionality:
            assert not pattern.match(other.example), (name, other.example)
    for text in ("15 year", "2 hours", "10 ms", "20 °C", "-3 mrad", "0.5 g0"):
        matched = bool(pattern.match(text))
        try:
            parse_quantity(text, name)
        except UnitError:
            assert not matched, (name, text)
        else:
            assert matched, (name, text)


def test_unit_patterns_do_not_depend_on_what_was_parsed_before() -> None:
    unit_pattern.cache_clear()
    before = unit_pattern("time")
    for text in ("10 ms", "3 us", "2 ks"):
        parse_quantity(text, "time")  # pint caches the prefixed units it meets
    unit_pattern.cache_clear()
    assert unit_pattern("time") == before


_REGISTRY_PROBE = """
import json
from ecssgyro.core.units import DIMENSIONS, si_value, ureg
print(json.dumps({
    "units": sorted(ureg._units), "prefixes": sorted(ureg._prefixes),
    "si": [si_value(d.example, d.name) for d in DIMENSIONS.values()],
}))
"""


def _registry_in_fresh_process(cache: Path) -> dict[str, object]:
    env = {**os.environ, "ECSSGYRO_CACHE_DIR": str(cache)}
    out = subprocess.run(
        [sys.executable, "-c", _REGISTRY_PROBE], env=env, capture_output=True, text=True, check=True
    ).stdout
    return dict(json.loads(out))


def test_cached_definitions_build_the_registry_pint_builds(tmp_path: Path) -> None:
    """The parsed definitions are kept once and give the registry of pint's own loading,
    whether the cache is missing, present, corrupt or cannot be written."""
    import pint

    from ecssgyro.core.units import _definitions

    plain: pint.UnitRegistry[Any] = pint.UnitRegistry(None, autoconvert_offset_to_baseunit=False)
    plain.load_definitions(_definitions())
    plain.default_system = "mks"
    plain.define("LSB = [data_count] = lsb")
    expected = {
        "units": sorted(plain._units),
        "prefixes": sorted(plain._prefixes),
        "si": [si_value(d.example, d.name) for d in DIMENSIONS.values()],
    }
    cache = tmp_path / "cache"
    assert _registry_in_fresh_process(cache) == expected  # parsed, then written
    (kept,) = cache.glob("units-*.pickle")
    assert _registry_in_fresh_process(cache) == expected  # read back
    kept.write_bytes(b"not a pickle")
    assert _registry_in_fresh_process(cache) == expected
    blocked = tmp_path / "file"
    blocked.write_text("a file where the cache folder would be", encoding="utf-8")
    assert _registry_in_fresh_process(blocked / "cache") == expected
