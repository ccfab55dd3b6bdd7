"""Compiled inner loops of the Allan-family variances: one fused pass over the data per tau.

numpy slicing computes ``x[2m:] - 2 x[m:] + x[:-2m]`` with several full-length temporaries
per tau; these loops read each sample once per tau and keep nothing but a running sum,
which is what makes a dense tau grid on 1e7 samples cheap and keeps the extra memory at the
one phase array. Partial sums are accumulated per block so that rounding stays at the level
of a pairwise sum.
"""

from __future__ import annotations

import numba
import numpy as np
import numpy.typing as npt

_FAST = {"reassoc", "nsz", "contract"}
_BLOCK = 4096


@numba.njit(cache=True, fastmath=_FAST, nogil=True)
def phase_from_rate(
    rate: npt.NDArray[np.float64], dt: float, mean: float
) -> npt.NDArray[np.float64]:
    """x[0] = 0, x[k] = dt * sum(rate[:k] - mean): the angle with the mean rate removed."""
    n = rate.shape[0]
    phase = np.empty(n + 1, dtype=np.float64)
    phase[0] = 0.0
    acc = 0.0
    for i in range(n):
        acc += rate[i] - mean
        phase[i + 1] = acc * dt
    return phase


@numba.njit(cache=True, fastmath=_FAST, nogil=True)
def _blocked_sum(
    x0: npt.NDArray[np.float64],
    x1: npt.NDArray[np.float64],
    x2: npt.NDArray[np.float64],
    x3: npt.NDArray[np.float64],
    order: int,
) -> float:
    """The sum on strided views (non-overlapping estimators), loads gathered."""
    count = x0.shape[0]
    total = 0.0
    for start in range(0, count, _BLOCK):
        stop = min(start + _BLOCK, count)
        block = 0.0
        if order == 2:
            for i in range(start, stop):
                d = x2[i] - 2.0 * x1[i] + x0[i]
                block += d * d
        else:
            for i in range(start, stop):
                d = x3[i] - 3.0 * x2[i] + 3.0 * x1[i] - x0[i]
                block += d * d
        total += block
    return total


@numba.njit(cache=True, fastmath=_FAST, nogil=True)
def _contiguous_sum(
    x0: npt.NDArray[np.float64],
    x1: npt.NDArray[np.float64],
    x2: npt.NDArray[np.float64],
    x3: npt.NDArray[np.float64],
    order: int,
) -> float:
    """The sum on contiguous views (overlapping estimators), with unsigned indices.

    numba wraps a negative signed index around, and that select turns each load of the
    vectorised loop into a gather: 0.9 ns per sample instead of 0.16 from cache. Unsigned
    indices keep plain vector loads and the same lanes and order of summation, so the sums
    are the same to the last bit (the strided loop of `_blocked_sum` keeps signed indices:
    unsigned ones would change how it is vectorised, and so its last bits).
    """
    count = x0.shape[0]
    total = 0.0
    for start in range(0, count, _BLOCK):
        stop = min(start + _BLOCK, count)
        block = 0.0
        first, last = numba.uint64(start), numba.uint64(stop)
        if order == 2:
            for i in range(first, last):
                d = x2[i] - 2.0 * x1[i] + x0[i]
                block += d * d
        else:
            for i in range(first, last):
                d = x3[i] - 3.0 * x2[i] + 3.0 * x1[i] - x0[i]
                block += d * d
        total += block
    return total


@numba.njit(cache=True, fastmath=_FAST, nogil=True)
def sum_difference_squared(x: npt.NDArray[np.float64], m: int, stride: int, order: int) -> float:
    """sum over i = 0, stride, 2 stride, ... of the squared order-th difference at spacing m.

    order 2: (x[i+2m] - 2 x[i+m] + x[i])**2 (Allan); order 3:
    (x[i+3m] - 3 x[i+2m] + 3 x[i+m] - x[i])**2 (Hadamard). The overlapping case (stride 1)
    runs on shifted contiguous views, which the compiler vectorises.
    """
    count = (x.shape[0] - order * m - 1) // stride + 1
    last = order * m if order == 3 else 0
    if stride == 1:
        return _contiguous_sum(
            x[:count], x[m : m + count], x[2 * m : 2 * m + count], x[last : last + count], order
        )
    span = (count - 1) * stride + 1
    return _blocked_sum(
        x[:span:stride],
        x[m : m + span : stride],
        x[2 * m : 2 * m + span : stride],
        x[last : last + span : stride],
        order,
    )


@numba.njit(cache=True, fastmath=_FAST, nogil=True)
def sum_modified_squared(x: npt.NDArray[np.float64], m: int) -> float:
    """Modified Allan sum: sum over j of (sum_{i=j}^{j+m-1} x[i+2m] - 2 x[i+m] + x[i])**2.

    The inner sum over m terms is carried as a running sum: each step adds the term entering
    the window and removes the one leaving it (the update of adev_lib.c / allantools).
    """
    count = x.shape[0] - 3 * m + 1
    inner = 0.0
    for i in range(m):
        inner += x[i + 2 * m] - 2.0 * x[i + m] + x[i]
    total = inner * inner
    block = 0.0
    for j in range(1, count):
        i = j - 1
        inner += x[i + 3 * m] - 3.0 * x[i + 2 * m] + 3.0 * x[i + m] - x[i]
        block += inner * inner
        if j % _BLOCK == 0:
            total += block
            block = 0.0
    return total + block
