"""Each stage of the chain alone, against its closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.signal

from ecssgyro.sim import chain

EARTH = 7.292115e-5


def test_earth_rate_enu_closed_form() -> None:
    lat = math.radians(43.56)
    east, north, up = chain.earth_rate_enu(lat)
    assert east == 0.0
    assert north == pytest.approx(EARTH * math.cos(lat))
    assert up == pytest.approx(EARTH * math.sin(lat))
    # 15.041 deg/h in total (DESIGN.md)
    assert math.hypot(north, up) * 180 / math.pi * 3600 == pytest.approx(15.041, abs=1e-3)


def test_rotate_about_quarter_turn() -> None:
    out = chain.rotate_about(
        np.array([0.0, 0.0, 1.0]), np.array([math.pi / 2]), np.array([1.0, 0, 0])
    )
    assert out[:, 0] == pytest.approx([0.0, 1.0, 0.0], abs=1e-15)


def test_sensing_axis_half_cone_and_unit_norm() -> None:
    nominal = np.array([0.0, 0.0, 1.0])
    axis = chain.sensing_axis(nominal, 3e-3, 4e-3)
    assert np.linalg.norm(axis) == pytest.approx(1.0, abs=1e-15)
    # the half-cone projection is the root sum square of both projections (5.4.5.1b)
    assert math.sin(math.acos(axis @ nominal)) == pytest.approx(5e-3, rel=1e-9)
    x, y = chain.srf_basis(nominal)
    assert axis @ x == pytest.approx(3e-3) and axis @ y == pytest.approx(4e-3)


def test_project_picks_the_axis_component() -> None:
    omega = np.array([[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]])
    assert chain.project(omega, np.array([0.0, 1.0, 0.0])).tolist() == [3.0, 4.0]


@pytest.mark.parametrize("kind", ["dead-zone", "lock-in"])
def test_deadband(kind: str) -> None:
    width = 2.0
    omega = np.array([-5.0, -2.5, -1.9, 0.0, 1.0, 1.99, 2.0, 3.0, 10.0])
    out = chain.deadband(omega, width, kind)
    inside = np.abs(omega) < width
    assert not out[inside].any()
    if kind == "dead-zone":
        assert out[~inside].tolist() == omega[~inside].tolist()
    else:
        expected = np.sign(omega) * np.sqrt(np.maximum(omega**2 - width**2, 0))
        assert out == pytest.approx(expected)
    # the output never varies by more than 0 % of the input variation inside the band
    assert chain.deadband(omega, 0.0, kind) is omega


def test_scale_factor_error_terms() -> None:
    omega = np.array([-10.0, 0.0, 5.0, 10.0])
    eps = chain.scale_factor_error(
        omega, error=1e-4, non_linearity=5e-5, asymmetry=2e-5, input_range=10.0, thermal=1e-6
    )
    expected = 1e-4 + 5e-5 * np.abs(omega) / 10 + 1e-5 * np.sign(omega) + 1e-6
    assert eps == pytest.approx(expected)
    # 5.4.1: SF x measurement = rate with SF = 1 + eps; applied / measured - 1 gives eps back
    measured = chain.apply_scale_factor(omega, eps)
    assert measured == pytest.approx(omega / (1 + expected))
    assert omega[-1] / measured[-1] - 1 == pytest.approx(expected[-1])


def test_bias_model_terms() -> None:
    dT = np.array([0.0, 10.0])
    rate = np.array([0.0, 0.01])
    b = chain.bias_model(
        constant=1.0,
        temperature_sensitivity=0.1,
        temperature_offset=dT,
        gradient_sensitivity=100.0,
        temperature_rate=rate,
        extra=0.5,
    )
    assert b.tolist() == pytest.approx([1.5, 1.0 + 1.0 + 1.0 + 0.5])


def test_saturation_at_input_range() -> None:
    clipped, over = chain.saturate(np.array([-30.0, -20.0, 0.0, 19.9, 25.0]), 20.0)
    assert clipped.tolist() == [-20.0, -20.0, 0.0, 19.9, 20.0]
    assert over.tolist() == [True, False, False, False, True]


def _response(order: int, ratio: float, fr: float, fs: float, f: float) -> complex:
    b, a = chain.butterworth(order, ratio * fr, fs)
    _, h = scipy.signal.freqz(b, a, worN=[f], fs=fs)
    return complex(h[0])


def test_butterworth_meets_the_5_4_10_2_template() -> None:
    """Default filter: 2nd order, cut-off 1.02 Fr, on the internal grid (Fs_int = 16 Fr)."""
    fr, fs = 2.5, 40.0
    b, a = chain.butterworth(2, 1.02 * fr, fs)
    assert sum(b) / sum(a) == pytest.approx(1.0)  # 0 dB static gain
    freqs = np.linspace(1e-3, fs / 2 * 0.999, 4000)
    _, h = scipy.signal.freqz(b, a, worN=freqs, fs=fs)
    gain_db = 20 * np.log10(np.abs(h))
    assert gain_db.max() <= 3.0  # overshoot
    phase = -math.degrees(np.angle(_response(2, 1.02, fr, fs, fr / 16)))
    assert phase <= 6.0
    assert phase == pytest.approx(4.97, abs=0.1)  # analog value of DESIGN.md; warping is small
    at_fr = 20 * math.log10(abs(_response(2, 1.02, fr, fs, fr)))
    assert -3.0 <= at_fr == pytest.approx(-2.84, abs=0.05)
    at_625 = 20 * math.log10(abs(_response(2, 1.02, fr, fs, 6.25 * fr)))
    assert at_625 <= -14.0


def test_third_order_butterworth_fails_the_phase() -> None:
    phase = -math.degrees(np.angle(_response(3, 1.02, 2.5, 40.0, 2.5 / 16)))
    assert phase > 6.0
    assert phase == pytest.approx(7.0, abs=0.15)


def test_anti_alias_starts_at_rest_and_keeps_dc() -> None:
    b, a = chain.butterworth(2, 2.5, 40.0)
    out = chain.anti_alias(np.full(200, 3.0), b, a)
    assert out == pytest.approx(np.full(200, 3.0))


def test_integrate_and_sample_constant_rate() -> None:
    rate = np.full(40, 2.0)
    inc = chain.integrate_and_sample(rate, 0.025, 4)
    assert inc == pytest.approx(np.full(10, 0.2))
    assert chain.point_sample(np.arange(8.0), 4).tolist() == [3.0, 7.0]


def test_cumulate_restarts_at_segment_starts() -> None:
    inc = np.ones(6)
    start = np.array([0, 0, 0, 3, 3, 3])
    assert chain.cumulate(inc, start).tolist() == [1, 2, 3, 1, 2, 3]


def test_delay_whole_samples() -> None:
    x = np.arange(5.0)
    assert chain.delay(x, 2).tolist() == [0, 0, 0, 1, 2]
    assert chain.delay(x, 0) is x


def test_time_tag_jitter_bound_and_quantum() -> None:
    t = (np.arange(100_000) + 1) * 0.01
    jitter, quantum, sf = 20e-6, 1e-6, 50e-6
    tags = chain.time_tags(
        t, scale_factor_error=sf, jitter=jitter, quantum=quantum, rng=np.random.default_rng(0)
    )
    error = tags - t * (1 + sf)
    # consecutive datation errors differ by at most the jitter, plus one quantum
    assert np.max(np.abs(np.diff(error))) <= jitter + quantum + 1e-12
    assert np.max(np.abs(np.diff(error))) > 0.8 * jitter  # the jitter is really there
    assert np.allclose(tags / quantum, np.round(tags / quantum), atol=1e-6)
    # the time tag scale factor error shows in a fit of tag against true time
    slope = np.polyfit(t, tags, 1)[0]
    assert slope - 1.0 == pytest.approx(sf, rel=1e-3)


def test_freeze_holds_the_last_good_value() -> None:
    x = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    frozen = np.array([False, False, True, True, False, True])
    assert chain.freeze(x, frozen).tolist() == [1, 2, 2, 2, 5, 5]
    assert chain.freeze(x, np.array([True] * 2 + [False] * 4)).tolist() == [1, 1, 3, 4, 5, 6]


def test_first_order_lag_step_response() -> None:
    dt, tau = 0.1, 5.0
    out = chain.first_order_lag(np.ones(100), dt, tau, 0.0)
    t = (np.arange(100) + 1) * dt
    assert out == pytest.approx(1.0 - np.exp(-t / tau))
