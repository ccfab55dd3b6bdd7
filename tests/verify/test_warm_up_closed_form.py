"""Warm-up to full performance (4.4.1a, 5.4.8) on a hand-made switch-on: the bias settles
after the first window of 50 s, the noise only after 300 s; full performance waits for each
performance the spec names that a static record shows, and names those it cannot show."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from ecssgyro.verify.results import Results
from tests.verify.handmade import DEG_PER_H, HandRecord, white, write_campaign
from tests.verify.simulated import run

DT = 0.1
LENGTH = 1000.0
TAU = 30.0  # s, bias transient 1 deg/h * exp(-t / TAU)
NOISY_UNTIL = 300.0
T = 50.0


def _sigma(arw_deg_sqrt_h: float) -> float:
    """Per-sample rate std (deg/h) of white rate noise of that ARW: N / sqrt(dt)."""
    return arw_deg_sqrt_h / math.sqrt(DT / 3600)


BIAS = "  - {id: B, metric: bias.compensated, limit: 0.1 deg/h, observation_time: 50 s}\n"
ARW = "  - {id: N, metric: noise.arw, limit: 0.001 deg/sqrt(h)}\n"
SF = "  - {id: S, metric: scale-factor.compensated, nominal: 1, limit: 100 ppm}\n"
WU = "  - {id: WU, metric: warm-up.duration, limit: 400 s}\n"


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("warm-up-closed-form")
    time = np.arange(0.0, LENGTH, DT)
    # twice the ARW limit before 300 s, 0.3 of it after; even the noisy window means
    # (0.38 deg/h / sqrt(500) = 0.017 deg/h) stay well within the bias tolerance
    noise = np.where(
        time < NOISY_UNTIL,
        white(len(time), _sigma(0.002), seed=8),
        white(len(time), _sigma(0.0003), seed=9),
    )
    rate = (np.exp(-time / TAU) + noise) * DEG_PER_H
    record = HandRecord("switch-on", "switch-on", time, rate, start="switch-on")
    return write_campaign(folder, [record])


def _warm_up(campaign: Path, requirements: str) -> Results:
    folder = campaign.parent / f"spec-{len(requirements)}"
    folder.mkdir(exist_ok=True)
    return run(folder, "requirements:\n" + requirements, campaign)


def test_the_noise_named_by_the_spec_holds_the_warm_up_until_it_settles(
    campaign: Path,
) -> None:
    found = _warm_up(campaign, BIAS + ARW + WU).requirement("WU")
    assert found.measured is not None
    # the last window of T over the ARW limit is 250-300 s: its middle, half a window
    assert found.measured.si == pytest.approx(275.0)
    assert found.measured.uncertainty_si == pytest.approx(T / 2)
    assert "the noise came last in 1 of 1 switch-ons" in found.justification
    assert found.verdict == "compliant"


def test_on_the_bias_alone_the_warm_up_ends_with_the_transient(campaign: Path) -> None:
    found = _warm_up(campaign, BIAS + WU).requirement("WU")
    assert found.measured is not None
    # window means of 1 deg/h exp(-t / TAU): (TAU / T) (exp(-k T / TAU) - exp(-(k + 1) T / TAU))
    means = [TAU / T * (math.exp(-k * T / TAU) - math.exp(-(k + 1) * T / TAU)) for k in range(4)]
    last_outside = max(k for k, m in enumerate(means) if m > 0.1)  # 0.487, then 0.092
    assert found.measured.si == pytest.approx(last_outside * T + T / 2)  # 25 s


def test_a_performance_a_static_record_cannot_follow_is_named(campaign: Path) -> None:
    found = _warm_up(campaign, BIAS + ARW + SF + WU).requirement("WU")
    assert found.verdict == "partially-compliant"
    assert "do not follow S (scale-factor.compensated)" in found.justification
