"""Stated uncertainties cover the truth with noise: about 95 % of cases within 2 sigma."""

from __future__ import annotations

import math

import numpy as np

from ecssgyro.analysis.frequency import fit_sine
from ecssgyro.analysis.misalignment import Position, multi_axis_alignment
from ecssgyro.analysis.scale_factor import RunMean, asymmetry, fit_scale_factor
from ecssgyro.analysis.timing import warm_up

SEEDS = range(40)


def covered(errors: list[float], sigmas: list[float]) -> float:
    return float(np.mean(np.abs(np.array(errors)) <= 2 * np.array(sigmas)))


def test_sine_fit_amplitude_and_phase() -> None:
    t = np.arange(0.0, 2.0, 0.002)
    amp_err, amp_sig, ph_err, ph_sig = [], [], [], []
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        y = 1.5 * np.sin(2 * math.pi * 7 * t + 0.3) + 0.2 * rng.standard_normal(len(t))
        fit = fit_sine(t, y, 7.0)
        amp_err.append(fit.amplitude - 1.5)
        amp_sig.append(fit.amplitude_uncertainty)
        ph_err.append(fit.phase - 0.3)
        ph_sig.append(fit.phase_uncertainty)
    assert covered(amp_err, amp_sig) >= 0.85
    assert covered(ph_err, ph_sig) >= 0.85


def test_asymmetry_uncertainty() -> None:
    errors, sigmas = [], []
    rates = np.array([-1.0, -0.5, -0.1, 0.1, 0.5, 1.0])
    sigma = 1e-5
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        runs = [
            RunMean(
                w,
                w * (1 - (50e-6 if w > 0 else -50e-6)) + sigma * rng.standard_normal(),
                sigma,
                1.0,
                1.0,
                100,
                None,
            )
            for w in rates
        ]
        result = asymmetry(fit_scale_factor(runs))
        errors.append(result.estimate - 100e-6)
        sigmas.append(result.uncertainty)
    assert covered(errors, sigmas) >= 0.85


def test_multi_axis_alignment_uncertainty() -> None:
    errors, sigmas = [], []
    true = np.eye(3)
    true[0] = [1.0, 2e-4, -1e-4]
    true[0] /= np.linalg.norm(true[0])
    expected = math.acos(float(true[0, 0]))
    noise = 1e-6
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        positions = [
            Position(
                0.1 * axis, true @ (0.1 * axis) + noise * rng.standard_normal(3), np.full(3, noise)
            )
            for axis in np.vstack([np.eye(3), -np.eye(3), np.eye(3) * 0.5, -np.eye(3) * 0.5])
        ]
        result = multi_axis_alignment(positions, np.eye(3))
        errors.append(result.absolute_errors[0] - expected)
        sigmas.append(result.absolute_uncertainties[0])
    assert covered(errors, sigmas) >= 0.85


def test_warm_up_drift_uncertainty() -> None:
    errors, sigmas = [], []
    t = np.arange(0.0, 4000.0, 1.0)
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        rate = 1e-5 * np.exp(-t / 200.0) + 1e-6 * rng.standard_normal(len(t))
        result = warm_up(t, rate, tolerance=1e-6, window=50.0)
        truth = 1e-5 * 200.0 * (1 - math.exp(-result.duration / 200.0))
        errors.append(result.excess_drift - truth)
        sigmas.append(result.drift_uncertainty)
    assert covered(errors, sigmas) >= 0.8
