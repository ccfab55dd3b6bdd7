"""Hostile YAML gets a SpecError, never a crash, a hang or a traceback of another kind."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ecssgyro.core.errors import SpecError
from ecssgyro.core.yaml import parse_yaml
from ecssgyro.spec.loader import validate_spec

BILLION_LAUGHS = b"""\
a: &a ["x","x","x","x","x","x","x","x","x"]
b: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]
c: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]
d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]
e: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]
f: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]
g: &g [*f,*f,*f,*f,*f,*f,*f,*f,*f]
h: &h [*g,*g,*g,*g,*g,*g,*g,*g,*g]
i: &i [*h,*h,*h,*h,*h,*h,*h,*h,*h]
"""


def test_alias_bomb_is_refused() -> None:
    with pytest.raises(SpecError, match="expands to more than"):
        parse_yaml(BILLION_LAUGHS, "bomb.yaml")


@pytest.mark.parametrize("depth", [100, 10_000])
def test_deep_nesting_is_refused(depth: int) -> None:
    with pytest.raises(SpecError, match="nested"):
        parse_yaml(b"[" * depth + b"]" * depth, "deep.yaml")


def test_huge_integer_is_refused_with_its_line() -> None:
    with pytest.raises(SpecError) as caught:
        parse_yaml(b"document:\n  id: X\nn: " + b"9" * 50_000 + b"\n", "big.yaml")
    assert caught.value.where is not None and caught.value.where.line == 3


def test_huge_float_is_infinite_and_refused_as_a_quantity() -> None:
    document = parse_yaml(b"document: {id: X}\ntiming: {measurement_frequency: 1e999 Hz}\n")
    spec, findings = validate_spec(document)
    assert spec is None and "finite" in findings[0].message


def test_binary_junk_is_refused() -> None:
    with pytest.raises(SpecError, match="NUL"):
        parse_yaml(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", "image.yaml")
    with pytest.raises(SpecError, match="UTF-8"):
        parse_yaml(b"document: \xff\xfe\n", "latin.yaml")


def test_oversized_file_is_refused() -> None:
    with pytest.raises(SpecError, match="at most"):
        parse_yaml(b"#" * 6_000_000, "huge.yaml")


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.binary(max_size=400))
def test_arbitrary_bytes_never_crash(raw: bytes) -> None:
    try:
        document = parse_yaml(raw, "fuzz.yaml")
    except SpecError:
        return
    validate_spec(document)


YAML_ALPHABET = st.sampled_from(
    [*list("abc:-[]{}&*!|>'\"#,? \n\t0123456789.e"), "document:", "id: X", "  ", "- ", "<<: "]
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(YAML_ALPHABET, max_size=80).map("".join))
def test_yaml_like_text_never_crashes(text: str) -> None:
    try:
        document = parse_yaml(text.encode(), "fuzz.yaml")
    except SpecError:
        return
    validate_spec(document)


@pytest.mark.parametrize("text", ["!a <<: ", "!a key: 1", "? !!python/name:os.system\n: 1"])
def test_tagged_keys_are_refused(text: str) -> None:
    """Found by the fuzz test: a tag on a mapping key once escaped the tag check."""
    with pytest.raises(SpecError):
        parse_yaml(text.encode(), "tagged.yaml")
