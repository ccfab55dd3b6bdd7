"""Anti-aliasing template (5.4.10.2) against the reference figures of DESIGN.md and closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.frequency import (
    AnalogFilter,
    AntiAliasingTemplate,
    DigitalFilter,
    check_declared_filter,
    check_measured_response,
)

FR, FS = 10.0, 100.0
TEMPLATE = AntiAliasingTemplate(filter_frequency=FR, sampling_frequency=FS)


def by_name(check, name):  # type: ignore[no-untyped-def]
    return next(p for p in check.points if p.name == name)


def test_second_order_butterworth_at_1_02_fr_passes() -> None:
    check = check_declared_filter(AnalogFilter.butterworth(2, 1.02 * FR), TEMPLATE)
    assert check.passed
    assert math.degrees(by_name(check, "phase at Fr/16").value) == pytest.approx(4.97, abs=0.005)
    assert by_name(check, "gain at Fr").value == pytest.approx(-2.84, abs=0.005)
    assert by_name(check, "gain at 6.25 Fr").value == pytest.approx(-31.5, abs=0.05)
    assert by_name(check, "overshoot").value == pytest.approx(0.0, abs=1e-6)
    assert by_name(check, "static gain").value == pytest.approx(0.0, abs=1e-9)


def test_second_order_butterworth_at_fr_misses_by_0_01_db() -> None:
    check = check_declared_filter(AnalogFilter.butterworth(2, FR), TEMPLATE)
    assert not check.passed
    at_fr = by_name(check, "gain at Fr")
    assert at_fr.margin == pytest.approx(-0.0103, abs=0.0005)  # -3.0103 dB
    assert [p.name for p in check.failed] == ["gain at Fr"]


def test_third_order_butterworth_fails_phase() -> None:
    check = check_declared_filter(AnalogFilter.butterworth(3, 1.02 * FR), TEMPLATE)
    phase = by_name(check, "phase at Fr/16")
    assert math.degrees(phase.value) == pytest.approx(7.0, abs=0.05)
    assert not phase.passed
    assert [p.name for p in check.failed] == ["phase at Fr/16"]


def test_half_sample_delay_adds_phase() -> None:
    plain = check_declared_filter(AnalogFilter.butterworth(2, 1.02 * FR), TEMPLATE)
    delayed = check_declared_filter(
        AnalogFilter.butterworth(2, 1.02 * FR, delay=0.5 / FS), TEMPLATE
    )
    extra = 360 * (FR / 16) * 0.5 / FS  # degrees
    difference = by_name(delayed, "phase at Fr/16").value - by_name(plain, "phase at Fr/16").value
    assert math.degrees(difference) == pytest.approx(extra, rel=1e-9)


def test_digital_two_tap_average_closed_form() -> None:
    # H = (1 + z^-1)/2: |H| = cos(pi f / Fs), phase = -pi f / Fs.
    check = check_declared_filter(DigitalFilter((0.5, 0.5), (1.0,), FS), TEMPLATE)
    assert by_name(check, "gain at Fr").value == pytest.approx(
        20 * math.log10(math.cos(math.pi * FR / FS)), abs=1e-9
    )
    assert by_name(check, "phase at Fr/16").value == pytest.approx(
        math.pi * FR / 16 / FS, abs=1e-12
    )
    assert not by_name(check, "gain at 6.25 Fr").passed  # a moving average barely attenuates


def test_fr_above_nyquist_fails() -> None:
    template = AntiAliasingTemplate(filter_frequency=60.0, sampling_frequency=FS)
    check = check_declared_filter(AnalogFilter.butterworth(2, 61.2), template)
    assert not by_name(check, "Fr below Fs/2").passed


def test_measured_response_interpolated() -> None:
    f = np.geomspace(0.1, 100.0, 200)
    x = f / (1.02 * FR)
    h = 1 / (1 - x**2 + 1j * math.sqrt(2) * x)
    check = check_measured_response(f, np.abs(h), np.angle(h), TEMPLATE)
    assert check.passed
    assert by_name(check, "gain at Fr").value == pytest.approx(-2.84, abs=0.01)
    with pytest.raises(Exception, match="must contain frequencies"):
        check_measured_response(f[:100], np.abs(h[:100]), np.angle(h[:100]), TEMPLATE)
