"""Closed-form checks of the stability, deadband and envelope computations."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.scale_factor import RunMean
from ecssgyro.data.campaign import EolAllowance
from ecssgyro.verify.analyses import ANALYSES
from ecssgyro.verify.analyses.envelope import arw_from_window
from ecssgyro.verify.judging import allowances_for
from ecssgyro.verify.procedures.envelope import (
    about_remaining_axes,
    envelope_bounds,
    merged_runs,
    read_deadband,
)
from ecssgyro.verify.procedures.stability import epochs, periodic_groups
from ecssgyro.verify.registry import PROCEDURES

DEG_H = math.pi / 180 / 3600
ARCSEC = math.pi / 180 / 3600


def _run(applied: float, measured: float, sigma: float = 1e-9) -> RunMean:
    return RunMean(applied, measured, sigma, 100.0, 0.0, 1000, None)


def _dead_zone(rates_deg_h: list[float], width_deg_h: float, sigma: float = 1e-9) -> list[RunMean]:
    return [
        _run(r * DEG_H, 0.0 if abs(r) < width_deg_h else r * DEG_H, sigma * DEG_H)
        for r in rates_deg_h
    ]


STAIRCASE = [-2.0, -1.0, -0.5, -0.25, 0.0, 0.25, 0.5, 1.0, 2.0]


def test_a_dead_zone_is_read_between_the_last_rate_inside_and_the_first_outside() -> None:
    inner, step, is_open, near = read_deadband(_dead_zone(STAIRCASE, 1.5), threshold=0.1)
    # 1 deg/h still reads zero, 2 deg/h reads 2: the edge lies in [1, 2)
    assert inner == pytest.approx(1.0 * DEG_H)
    assert step == pytest.approx(1.0 * DEG_H)
    assert not is_open and not near


def test_no_deadband_is_zero_within_the_steps_next_to_zero() -> None:
    inner, step, is_open, _ = read_deadband(_dead_zone(STAIRCASE, 0.0), threshold=0.1)
    assert inner == 0.0
    assert step == pytest.approx(0.25 * DEG_H)
    assert not is_open


def test_a_deadband_wider_than_the_staircase_is_open() -> None:
    _, _, is_open, _ = read_deadband(_dead_zone(STAIRCASE, 5.0), threshold=0.1)
    assert is_open


def test_lock_in_is_inside_where_the_response_ratio_is_under_the_threshold() -> None:
    """Lock-in sqrt(w^2 - D^2), D = 0.9: the ratio from 1 to 2 deg/h is
    (sqrt(4 - 0.81) - sqrt(1 - 0.81)) / 1 = 1.35, from 0.5 to 1 it is 0.87: inside for a
    threshold of 0.9, outside for 0.5."""
    runs = [
        _run(r * DEG_H, math.copysign(math.sqrt(max(r * r - 0.81, 0.0)), r) * DEG_H)
        for r in STAIRCASE
    ]
    assert read_deadband(runs, threshold=0.9)[0] == pytest.approx(1.0 * DEG_H)
    assert read_deadband(runs, threshold=0.5)[0] == pytest.approx(0.5 * DEG_H)


def test_a_ratio_within_two_sigma_of_the_threshold_is_near() -> None:
    # noise of 0.02 deg/h on each mean: between 0.25 and 0.5 the ratio's sigma is 0.11
    runs = _dead_zone(STAIRCASE, 0.0, sigma=0.02)
    runs[6] = _run(0.5 * DEG_H, 0.27 * DEG_H, 0.02 * DEG_H)  # ratio (0.27-0.25)/0.25 = 0.08
    assert read_deadband(runs, threshold=0.1)[3]


def test_runs_at_one_rate_merge_by_inverse_variance() -> None:
    merged = merged_runs([_run(1.0, 2.0, 1.0), _run(1.0, 4.0, 2.0), _run(-1.0, -1.0, 1.0)])
    assert len(merged) == 2
    one = next(r for r in merged if r.applied_rate == 1.0)
    assert one.measured_rate == pytest.approx((2.0 * 1 + 4.0 * 0.25) / 1.25)
    assert one.uncertainty == pytest.approx(1 / math.sqrt(1.25))


def test_envelope_bounds_are_read_by_dimension_from_the_spec_texts() -> None:
    text = (
        "After a single failure that the health status reports as degrading, the ARW stays "
        "below 0.01 deg/sqrt(h) and the bias below 0.1 deg/h on the remaining channels."
    )
    bounds = envelope_bounds(text)
    assert bounds["arw"] == pytest.approx(0.01 * math.pi / 180 / 60)
    assert bounds["bias"] == pytest.approx(0.1 * DEG_H)
    assert envelope_bounds("the output stays usable") == {}
    assert envelope_bounds("bias below 2 deg/h, or 1 deg/h after 10 s")["bias"] == pytest.approx(
        DEG_H
    )


def test_arw_from_the_adev_at_one_second_of_white_rate_noise() -> None:
    n = 0.05 * math.pi / 180 / 60  # 0.05 deg/sqrt(h) in rad/sqrt(s)
    dt = 0.1
    rate = np.random.default_rng(3).standard_normal(6000) * n / math.sqrt(dt)
    found, sigma = arw_from_window(rate, dt)
    assert sigma == pytest.approx(n / math.sqrt(2 * (600 - 1)), rel=0.05)
    assert found == pytest.approx(n, abs=3 * sigma)


def test_the_procedures_and_analyses_are_registered() -> None:
    assert {"low_rate_runs", "degraded"} <= set(ANALYSES)
    assert {
        "scale-factor.deadband",
        "scale-factor.stability",
        "misalignment.stability.absolute",
        "misalignment.stability.relative",
        "misalignment.thermal-sensitivity.absolute",
        "misalignment.thermal-sensitivity.relative",
        "bias.max-over-life",
        "failure-detection.degraded-envelope",
    } <= set(PROCEDURES)


def test_periodic_groups_hold_both_signs() -> None:
    runs = [_run(r, r) for r in (1.0, 2.0, -1.0, 1.0, -2.0, -1.0, 3.0)]
    groups = periodic_groups(runs)
    assert [[r.applied_rate for r in g] for g in groups] == [
        [1.0, 2.0, -1.0],
        [1.0, -2.0],
        [-1.0, 3.0],
    ]
    assert periodic_groups([_run(1.0, 1.0), _run(2.0, 2.0)]) == []


def test_allowances_match_the_metric_its_family_or_a_glob() -> None:
    allowances = [
        EolAllowance(metric=m, kind="ageing", value="0.01 deg/h", analysis="A")
        for m in ("bias", "bias.*", "bias.max-over-life", "scale-factor", "bias.stab")
    ]
    found = allowances_for("bias.max-over-life", allowances)
    assert [a.metric for a in found] == ["bias", "bias.*", "bias.max-over-life"]


def test_records_hours_apart_form_one_epoch_of_a_yearly_stability() -> None:
    day = 86400.0
    found = epochs([0.0, 7200.0, 180 * day, 180 * day + 3600.0, 365 * day], 36.5 * day)
    assert len(set(found.values())) == 3
    assert found[7200.0] == found[0.0] != found[180 * day] == found[180 * day + 3600.0]


def test_an_envelope_for_the_remaining_channels_is_told_apart() -> None:
    assert about_remaining_axes("the bias below 0.1 deg/h on the remaining channels")
    assert about_remaining_axes("each remaining axis keeps its ARW below 0.5 deg/sqrt(h)")
    assert about_remaining_axes("the other axes stay within 1 deg/h")
    assert not about_remaining_axes("the failed axis keeps its bias below 5 deg/h")
