"""Data quantisation (5.4.11), frozen outputs (3.2.15), health statistics (4.8.2b, 5.4.12)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.output_health import data_quantisation, frozen_outputs, health_statistics
from ecssgyro.core.errors import AnalysisError

ARCSEC = math.pi / 180 / 3600


def test_lsb_of_increment_output() -> None:
    rng = np.random.default_rng(0)
    lsb = 0.01 * ARCSEC
    true = 1e-6 + 2e-7 * rng.standard_normal(5000)
    output = np.round(true / lsb) * lsb
    assert data_quantisation(output).estimate == pytest.approx(lsb, rel=1e-9)


def test_lsb_survives_unit_conversion_from_csv() -> None:
    # Counts written in deg/h and converted to rad/s carry float round-off.
    counts = np.random.default_rng(1).integers(-50, 50, 2000)
    deg_h = counts * 0.0125
    output = deg_h * (math.pi / 180 / 3600)
    assert data_quantisation(output).estimate == pytest.approx(
        0.0125 * math.pi / 180 / 3600, rel=1e-9
    )


def test_lsb_of_increments_differenced_from_a_quantised_counter() -> None:
    # The FMM's increments: a counter quantised in rad, differenced, written in arcsec.
    # Equal counts then differ by round-off (0.03 and 0.03 + 3e-16), which hid the LSB.
    rng = np.random.default_rng(3)
    lsb = 0.01 * ARCSEC
    angle = np.cumsum(1e-7 + 1e-7 * rng.standard_normal(5000))
    counter = np.floor(angle / lsb + 0.5) * lsb
    increments_arcsec = np.diff(counter) / ARCSEC
    assert len(np.unique(increments_arcsec)) > len(np.unique(np.round(increments_arcsec, 6)))
    found = data_quantisation(increments_arcsec * ARCSEC)
    assert found.estimate == pytest.approx(lsb, rel=1e-6)


def test_lsb_of_increments_from_a_counter_a_day_long() -> None:
    """After 28 h at Earth rate the counter holds about 5 rad: increments of 20 LSB then sit
    about 1e-11 of their value off the grid, far above a 1e-12 tolerance (the demo's Y and Z
    filtered outputs read 'no quantisation step' for that)."""
    rng = np.random.default_rng(4)
    lsb = 0.01 * ARCSEC
    step = 0.2 * ARCSEC  # one 50 Hz sample at about 10 deg/h
    angle = 5.0 + np.cumsum(step + 0.02 * ARCSEC * rng.standard_normal(20000))
    counter = np.floor(angle / lsb + 0.5) * lsb
    increments = np.diff(counter)
    off_grid = np.abs(increments / lsb - np.round(increments / lsb))
    assert np.max(off_grid) > 1e-12 * np.max(increments) / lsb  # the round-off is there
    assert data_quantisation(increments).estimate == pytest.approx(lsb, rel=1e-6)


def test_unquantised_output_is_refused() -> None:
    with pytest.raises(AnalysisError, match="no quantisation step"):
        data_quantisation(np.random.default_rng(2).standard_normal(1000))
    with pytest.raises(AnalysisError, match="constant output"):
        data_quantisation(np.ones(10))


def test_frozen_outputs() -> None:
    t = np.arange(1000) * 0.01
    applied = 0.1 * np.sin(t)
    output = applied.copy()
    output[200:230] = output[200]  # stuck for 30 samples while the input moves
    output[600:605] = output[600]  # too short to count
    result = frozen_outputs(t, output, min_repeats=10, applied_rate=applied)
    assert result.estimate == 1
    episode = result.episodes[0]
    assert (episode.start_index, episode.length) == (200, 30)
    assert episode.duration == pytest.approx(0.29)
    still = frozen_outputs(t, np.zeros(1000), min_repeats=10, applied_rate=np.zeros(1000))
    assert still.estimate == 0  # a constant input may give a constant output


def test_false_alarms_without_failures() -> None:
    n = 10_000
    t = np.arange(n) * 0.1
    valid = np.ones(n)
    valid[[100, 101, 5000]] = 0
    health = np.zeros(n, dtype=int)
    health[7000] = 0b100
    result = health_statistics(t, valid, health)
    assert result.false_alarm_samples == 4
    assert result.false_alarm_episodes == 3
    assert result.false_alarm_rate == pytest.approx(4 / n)
    assert result.bit_counts == {2: 1}
    clean = health_statistics(t, np.ones(n))
    assert clean.false_alarm_samples == 0
    assert clean.false_alarm_upper_95 == pytest.approx(3 / n, rel=0.01)


def test_detection_of_injected_failures() -> None:
    n = 1000
    t = np.arange(n) * 1.0
    injected = np.zeros(n, dtype=bool)
    for start in (100, 300, 500, 700):
        injected[start : start + 20] = True
    health = np.zeros(n, dtype=int)
    health[102:120] = 1  # detected 2 s late
    health[305:320] = 1
    health[500:520] = 1
    health[900] = 1  # false alarm
    result = health_statistics(t, np.ones(n), health, injected=injected)
    assert result.injected_failures == 4
    assert result.detected_failures == 3
    assert result.coverage == pytest.approx(0.75)
    np.testing.assert_allclose(result.detection_latencies, [2.0, 5.0, 0.0])
    assert result.false_alarm_samples == 1
