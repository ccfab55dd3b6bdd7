"""Allan-family deviations against published values (NIST SP1065 NBS14) and allantools."""

from __future__ import annotations

import allantools
import numpy as np
import pytest

from ecssgyro.analysis.allan import Variant, allan_deviation


def nbs14() -> np.ndarray:
    """The 1000-point NBS14 set: n0 = 1234567890, n_{i+1} = 16807 n_i mod (2**31 - 1)."""
    values = [1234567890]
    for _ in range(999):
        values.append((16807 * values[-1]) % (2**31 - 1))
    return np.array(values, dtype=np.float64) / (2**31 - 1)


# NIST SP1065 pp. 107-108, tau = 1, 10, 100 (DESIGN.md); HDEV is the non-overlapping one.
NBS14 = {
    Variant.NON_OVERLAPPING: [0.2922319, 0.09965736, 0.03897804],
    Variant.OVERLAPPING: [0.2922319, 0.09159953, 0.03241343],
    Variant.MODIFIED: [0.2922319, 0.06172376, 0.02170921],
    Variant.HADAMARD_NON_OVERLAPPING: [0.2943883, 0.1052754, 0.0391086],
}


@pytest.mark.parametrize("variant", list(NBS14))
def test_nbs14(variant: Variant) -> None:
    result = allan_deviation(nbs14(), 1.0, variant=variant, factors=np.array([1, 10, 100]))
    np.testing.assert_allclose(result.deviation, NBS14[variant], rtol=1e-6)


PEERS = {
    Variant.OVERLAPPING: allantools.oadev,
    Variant.NON_OVERLAPPING: allantools.adev,
    Variant.MODIFIED: allantools.mdev,
    Variant.HADAMARD: allantools.ohdev,
    Variant.HADAMARD_NON_OVERLAPPING: allantools.hdev,
}


@pytest.mark.parametrize("variant", list(PEERS))
@pytest.mark.parametrize("grid", ["dense", "octave", "all"])
def test_against_allantools_on_random_data(variant: Variant, grid: str) -> None:
    rng = np.random.default_rng(20261213)
    rate = 3.0 + rng.normal(size=5000) + np.cumsum(rng.normal(scale=0.01, size=5000))
    ours = allan_deviation(rate, 1.0, variant=variant, grid=grid, max_tau=1600.0)
    taus, devs, _, counts = PEERS[variant](rate, rate=1.0, data_type="freq", taus=ours.tau)
    assert taus.size > 10
    shared = np.isin(ours.tau, taus)
    np.testing.assert_array_equal(ours.tau[shared], taus)
    np.testing.assert_allclose(ours.deviation[shared], devs, rtol=1e-10)
    np.testing.assert_array_equal(ours.terms[shared], counts)


def test_sample_interval_scales_tau_and_not_the_deviation() -> None:
    rng = np.random.default_rng(7)
    rate = rng.normal(size=4000)
    ours = allan_deviation(rate, 0.01, grid="octave")
    taus, devs, _, _ = allantools.oadev(rate, rate=100.0, data_type="freq", taus="octave")
    shared = np.isin(np.round(ours.tau, 12), np.round(taus, 12))
    assert shared.sum() >= 8
    np.testing.assert_allclose(ours.deviation[shared], devs[: shared.sum()], rtol=1e-10)


def test_angle_input_equals_rate_input() -> None:
    rng = np.random.default_rng(8)
    rate = rng.normal(size=3000)
    angle = np.concatenate([[0.0], np.cumsum(rate) * 0.1])
    from_rate = allan_deviation(rate, 0.1)
    from_angle = allan_deviation(angle, 0.1, of="angle")
    np.testing.assert_allclose(from_angle.deviation, from_rate.deviation, rtol=1e-9)
