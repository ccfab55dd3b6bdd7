"""Properties of the FMM stages that hold for any input (hypothesis)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from ecssgyro.sim import chain, noise

finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)
rates = arrays(np.float64, st.integers(1, 300), elements=finite)


@settings(max_examples=60, deadline=None)
@given(increments=rates, lsb=st.floats(1e-3, 10.0))
def test_quantised_total_angle_within_half_lsb(increments: np.ndarray, lsb: float) -> None:
    exact = np.cumsum(increments)
    counted = noise.quantise_cumulated(exact, lsb)
    assert np.all(np.abs(counted - exact) <= 0.5 * lsb * (1 + 1e-9) + 1e-9 * np.abs(exact))


@settings(max_examples=60, deadline=None)
@given(omega=rates, width=st.floats(0.0, 100.0), kind=st.sampled_from(["dead-zone", "lock-in"]))
def test_deadband_never_amplifies_and_keeps_sign(
    omega: np.ndarray, width: float, kind: str
) -> None:
    out = chain.deadband(omega, width, kind)
    assert np.all(np.abs(out) <= np.abs(omega) + 1e-12)
    assert np.all(out * omega >= 0.0)
    assert not out[np.abs(omega) < width].any()


@settings(max_examples=60, deadline=None)
@given(omega=rates, limit=st.floats(1e-3, 500.0))
def test_saturation_bounds_and_flags(omega: np.ndarray, limit: float) -> None:
    clipped, over = chain.saturate(omega, limit)
    assert np.all(np.abs(clipped) <= limit)
    assert np.array_equal(clipped[~over], omega[~over])


@settings(max_examples=60, deadline=None)
@given(values=rates, data=st.data())
def test_freeze_only_repeats_earlier_values(values: np.ndarray, data: st.DataObject) -> None:
    frozen = data.draw(arrays(np.bool_, values.size))
    out = chain.freeze(values, frozen)
    assert np.array_equal(out[~frozen], values[~frozen])
    last_good = 0
    for k in range(values.size):
        if frozen[k]:
            assert out[k] == values[last_good]
        else:
            last_good = k


@settings(max_examples=40, deadline=None)
@given(
    t=arrays(np.float64, st.integers(2, 200), elements=st.floats(0.0, 1e4)),
    jitter=st.floats(0.0, 1e-2),
    seed=st.integers(0, 2**32 - 1),
)
def test_time_tag_jitter_bound(t: np.ndarray, jitter: float, seed: int) -> None:
    t = np.sort(t)
    tags = chain.time_tags(
        t, scale_factor_error=0.0, jitter=jitter, quantum=0.0, rng=np.random.default_rng(seed)
    )
    assert np.all(np.abs(np.diff(tags - t)) <= jitter + 1e-12)
