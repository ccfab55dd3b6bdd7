"""IEEE 952 closed forms as properties: slope and read-off level of each term, PSD <-> AVAR."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from ecssgyro.analysis.noise_fit import FLICKER_FLOOR, SLOPES, TERMS, basis
from ecssgyro.analysis.psd import allan_variance_of_psd, coefficient_from_psd, term_psd

coefficients = st.floats(min_value=1e-12, max_value=1e3, allow_nan=False)
taus = st.floats(min_value=1e-3, max_value=1e5, allow_nan=False)
terms = st.sampled_from(TERMS)


def term_adev(term: str, value: float, tau: float) -> float:
    return math.sqrt(float(basis(np.array([tau]))[0, TERMS.index(term)]) * value * value)


@given(terms, coefficients, taus)
def test_log_log_slope_of_each_term(term: str, value: float, tau: float) -> None:
    ratio = term_adev(term, value, 10.0 * tau) / term_adev(term, value, tau)
    assert math.isclose(math.log10(ratio), SLOPES[term], abs_tol=1e-9)


# Where each asymptote reads the coefficient directly (IEEE 952 Annex C / DESIGN.md table).
READ_OFF = {"Q": math.sqrt(3.0), "N": 1.0, "K": 3.0, "R": math.sqrt(2.0)}


@given(st.sampled_from(sorted(READ_OFF)), coefficients)
def test_read_off_levels(term: str, value: float) -> None:
    assert math.isclose(term_adev(term, value, READ_OFF[term]), value, rel_tol=1e-12)


@given(coefficients, taus)
def test_flicker_floor(value: float, tau: float) -> None:
    assert math.isclose(term_adev("B", value, tau), FLICKER_FLOOR * value, rel_tol=1e-12)
    assert math.isclose(FLICKER_FLOOR, 0.664, abs_tol=5e-4)


@given(st.sampled_from(["N", "B", "K"]), st.floats(min_value=1e-6, max_value=1e3))
@settings(max_examples=30, deadline=None)
def test_psd_and_allan_variance_agree(term: str, value: float) -> None:
    """The one-sided PSD of each term, through the Allan transfer function, gives its AVAR.

    The rate ramp is left out: it is not a stationary noise, and its f**-3 "PSD" gives a
    divergent integral; IEEE 952 lists it only as a trend.
    """
    tau = 1.0
    frequency = np.logspace(-7, 4, 400_001)
    psd = term_psd(term, value, frequency, 0.01)
    from_psd = allan_variance_of_psd(psd, frequency, tau)
    closed = term_adev(term, value, tau) ** 2
    assert math.isclose(from_psd, closed, rel_tol=2e-3)


@given(terms, coefficients, st.floats(min_value=1e-3, max_value=40.0))
def test_coefficient_from_psd_inverts_term_psd(term: str, value: float, f: float) -> None:
    level = float(term_psd(term, value, np.array([f]), 0.01)[0])
    assert math.isclose(coefficient_from_psd(term, f, level, 0.01), value, rel_tol=1e-9)


def test_arw_from_white_psd_in_engineering_units() -> None:
    # 1 deg/sqrt(h) of ARW: one-sided rate PSD 2 N**2, i.e. sqrt(PSD/2) = 60 deg/h/sqrt(Hz).
    deg_per_hour = math.pi / 180 / 3600
    arw = math.pi / 180 / 60  # 1 deg/sqrt(h) in rad/sqrt(s)
    level = float(term_psd("N", arw, np.array([1.0]), 1.0)[0])
    assert math.isclose(math.sqrt(level / 2) / deg_per_hour, 60.0, rel_tol=1e-12)
