"""The product section of a spec: quantities with units, unknown keys refused, checks."""

from __future__ import annotations

import textwrap

from ecssgyro.core.yaml import parse_yaml
from ecssgyro.spec.loader import validate_spec


def spec_text(product: str) -> bytes:
    return (
        "document:\n  id: X\nproduct:\n" + textwrap.indent(textwrap.dedent(product), "  ")
    ).encode()


def findings_of(product: str) -> list[str]:
    _, findings = validate_spec(parse_yaml(spec_text(product), "spec.yaml"))
    return [str(finding) for finding in findings if finding.severity == "error"]


def test_a_full_product_validates_and_keeps_the_users_text() -> None:
    text = """\
        name: G
        power: 10 W
        voltage: 28 V
        voltage_range: [22 V, 37 V]
        mass: 55 g
        dimensions: {width: 45 mm, depth: 3.9 cm, height: 22 mm}
        operating_temperature: [-40 degC, 85 degC]
        lifetime: 5 year
        environments_tested: [thermal vacuum]
    """
    spec, findings = validate_spec(parse_yaml(spec_text(text), "s.yaml"))
    assert spec is not None and spec.product is not None, findings
    assert spec.product.mass is not None and spec.product.mass.text == "55 g"
    assert spec.product.dimensions is not None and spec.product.dimensions.depth.si == 0.039


def test_a_power_in_volts_names_the_expected_dimension_at_its_line() -> None:
    [finding] = findings_of("name: G\npower: 10 V\n")
    assert finding.startswith("spec.yaml:5:")
    assert "power" in finding


def test_an_unknown_product_key_is_an_error_with_a_suggestion() -> None:
    [finding] = findings_of("name: G\nphotgraph: unit.png\n")
    assert "photgraph" in finding and "photograph" in finding


def test_the_nominal_voltage_lies_inside_the_range() -> None:
    [finding] = findings_of("name: G\nvoltage: 28 V\nvoltage_range: [4.5 V, 5.5 V]\n")
    assert "outside voltage_range" in finding
