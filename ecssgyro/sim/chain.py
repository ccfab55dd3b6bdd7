"""The stages of the FMM signal chain (5.5f), each a small pure function on SI arrays.

From inertial rate to output, as `ecssgyro.sim.engine` strings them:

1. stimuli and motion: `earth_rate_enu`, `rotate_about` (motion table), profile rendering;
2. reference frame projection: `sensing_axis` (transformation + misalignment), `project`;
3. scale factor error: `scale_factor_error`, `apply_scale_factor`;
4. measurement deadband: `deadband`;
5. bias: `bias_model`;
6. noise: `ecssgyro.sim.noise`;
7. saturation at the input range: `saturate`;
8. anti-aliasing filter: `butterworth`, `anti_alias`;
9. integration and sampling: `integrate_and_sample`, `point_sample`, `cumulate`;
10. delays: `delay`;
11. datation error: `time_tags`;
12. functional failures: `freeze`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
import scipy.signal

from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.constants import EARTH_RATE

BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]


def earth_rate_enu(latitude: float, earth_rate: float = EARTH_RATE) -> FloatArray:
    """The Earth rate in the local East-North-Up frame at a latitude in radians (5.2g)."""
    return np.array([0.0, earth_rate * math.cos(latitude), earth_rate * math.sin(latitude)])


def rotate_about(axis: FloatArray, angle: FloatArray, vector: FloatArray) -> FloatArray:
    """Rodrigues: `vector` (3,) rotated by each `angle` about the unit `axis`, shape (3, n)."""
    cos, sin = np.cos(angle), np.sin(angle)
    cross = np.cross(axis, vector)
    along = axis * float(axis @ vector)
    return (
        vector[:, None] * cos[None, :]
        + cross[:, None] * sin[None, :]
        + along[:, None] * (1.0 - cos)[None, :]
    )


def srf_basis(z_axis: FloatArray) -> tuple[FloatArray, FloatArray]:
    """X and Y of a sensing reference frame whose Z is `z_axis` (deterministic choice)."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(z_axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = helper - z_axis * float(helper @ z_axis)
    x /= np.linalg.norm(x)
    return x, np.cross(z_axis, x)


def sensing_axis(nominal: FloatArray, misalignment_x: float, misalignment_y: float) -> FloatArray:
    """The real sensing axis: the nominal one tilted by its projections on X and Y of its SRF.

    The half-cone misalignment is sqrt(mx^2 + my^2) (5.4.5.1b); the tilt is exact, not
    linearised, so large misalignments stay unit vectors.
    """
    x, y = srf_basis(nominal)
    tilted = nominal * math.sqrt(max(0.0, 1.0 - misalignment_x**2 - misalignment_y**2))
    return np.asarray(tilted + misalignment_x * x + misalignment_y * y, dtype=np.float64)


def project(omega_ref: FloatArray, axis: FloatArray) -> FloatArray:
    """Rate along one sensing axis from the rate vector in the reference frame, (3, n) -> (n,)."""
    out: FloatArray = transform(axis[None, :], omega_ref)[0]
    return out


def transform(matrix: FloatArray, vectors: FloatArray) -> FloatArray:
    """matrix (k, 3) times vectors (3, n), written out rather than through BLAS.

    A BLAS product of a few rows by a long array leaves OpenBLAS's worker threads spinning
    after each call: on a day-long record they burnt as much CPU as the whole model.
    """
    out = np.empty((matrix.shape[0], vectors.shape[1]), dtype=np.float64)
    for row, coefficients in enumerate(matrix):
        np.multiply(vectors[0], coefficients[0], out=out[row])
        out[row] += coefficients[1] * vectors[1]
        out[row] += coefficients[2] * vectors[2]
    return out


def deadband(omega: FloatArray, width: float, kind: str = "dead-zone") -> FloatArray:
    """Measurement deadband (3.2.13): no output variation for |rate| below the half-width D.

    ``dead-zone``: zero inside, the input outside; ``lock-in``: zero inside,
    sign(w) sqrt(w^2 - D^2) outside, the ring laser gyro lock-in law.
    """
    if width == 0.0:
        return omega
    inside = np.abs(omega) < width
    if kind == "lock-in":
        outside = np.sign(omega) * np.sqrt(np.maximum(omega * omega - width * width, 0.0))
        return np.where(inside, 0.0, outside)
    return np.where(inside, 0.0, omega)


def scale_factor_error(
    omega: FloatArray,
    *,
    error: float,
    non_linearity: float,
    asymmetry: float,
    input_range: float,
    thermal: FloatArray | float = 0.0,
) -> FloatArray:
    """Scale factor error eps(omega, T) = e0 + NL |w|/range + A sign(w)/2 + thermal part."""
    eps = np.full_like(omega, error) + thermal
    if non_linearity:
        eps += (non_linearity / input_range) * np.abs(omega)
    if asymmetry:
        eps += (0.5 * asymmetry) * np.sign(omega)
    return np.asarray(eps, dtype=np.float64)


def apply_scale_factor(omega: FloatArray, eps: FloatArray) -> FloatArray:
    """Measured rate from the true one, by the error equation of 5.4.1: SF x measurement =
    rate, with SF = SF0 (1 + eps) and SF0 = 1, so measurement = rate / (1 + eps).

    A positive error thus gives a smaller output, and the estimate of 5.4.4.3f (applied over
    measured, minus one) reads eps back.
    """
    return omega / (1.0 + eps)


def bias_model(
    *,
    constant: float,
    temperature_sensitivity: float,
    temperature_offset: FloatArray,
    gradient_sensitivity: float,
    temperature_rate: FloatArray,
    extra: FloatArray | float = 0.0,
) -> FloatArray:
    """Bias b = b0 + bT (T - Tref) + bdT dT/dt + extra (switch-on, environment, warm-up)."""
    bias = np.full_like(temperature_offset, constant) + extra
    if temperature_sensitivity:
        bias += temperature_sensitivity * temperature_offset
    if gradient_sensitivity:
        bias += gradient_sensitivity * temperature_rate
    return np.asarray(bias, dtype=np.float64)


def saturate(omega: FloatArray, input_range: float) -> tuple[FloatArray, BoolArray]:
    """Clip the rate to +-input range (3.2.18); also say where it was clipped."""
    over = np.abs(omega) > input_range
    return np.clip(omega, -input_range, input_range), over


def butterworth(order: int, cutoff: float, sample_rate: float) -> tuple[FloatArray, FloatArray]:
    """Digital Butterworth low-pass (b, a) with its -3 dB point at `cutoff` Hz.

    The bilinear transform is pre-warped at the cut-off, so the -3 dB point is exact.
    """
    b, a = scipy.signal.butter(order, cutoff, btype="low", fs=sample_rate)
    return np.asarray(b, dtype=np.float64), np.asarray(a, dtype=np.float64)


def anti_alias(
    omega: FloatArray, b: FloatArray, a: FloatArray, state: FloatArray | None = None
) -> tuple[FloatArray, FloatArray]:
    """Run the anti-aliasing filter; also return its state, to go on with the next chunk.

    Without a state the filter starts from rest at the first input value (no start transient).
    """
    if state is None:
        state = scipy.signal.lfilter_zi(b, a) * (omega[0] if omega.size else 0.0)
    filtered, state = scipy.signal.lfilter(b, a, omega, zi=state)
    return np.asarray(filtered, dtype=np.float64), np.asarray(state, dtype=np.float64)


def integrate_and_sample(omega_int: FloatArray, dt_int: float, oversampling: int) -> FloatArray:
    """Angular increment of each output interval: the internal rate integrated over it.

    Output sample k covers internal samples k M ... (k+1) M - 1; it is dated at the end of
    its interval, so an increment output lags the rate by half a sample (DESIGN.md).
    """
    n_out = omega_int.size // oversampling
    blocks = omega_int[: n_out * oversampling].reshape(n_out, oversampling)
    return np.asarray(blocks.sum(axis=1) * dt_int, dtype=np.float64)


def point_sample(omega_int: FloatArray, oversampling: int) -> FloatArray:
    """The internal signal read at the end of each output interval (filtered path)."""
    return np.asarray(omega_int[oversampling - 1 :: oversampling], dtype=np.float64)


@dataclass
class Counter:
    """What `cumulate` carries from one chunk to the next."""

    total: float = 0.0  # sum of every increment so far
    before: float = 0.0  # that sum just before the current segment began
    segment: int = -1  # record index of the current segment's first sample


def cumulate(
    increments: FloatArray, segment_first: IntArray, first: int = 0, counter: Counter | None = None
) -> FloatArray:
    """Cumulated angle restarting at 0 at each segment start (power-on or reset).

    `segment_first[k]` is the record index of the first sample of the segment that sample
    `first + k` is in; `counter` (updated) carries the sums between chunks.
    """
    counter = counter if counter is not None else Counter()
    # running[i]: the total after record sample first + i - 1 (running[0]: the carry)
    running = np.cumsum(np.concatenate(([counter.total], increments)))
    out = np.empty_like(increments)
    changes = np.flatnonzero(np.diff(segment_first)) + 1  # segment_first never decreases
    for start in segment_first[np.concatenate(([0], changes))] if increments.size else []:
        if start != counter.segment:
            counter.before = float(running[start - first]) if start >= first else counter.before
            counter.segment = int(start)
        inside = segment_first == start
        out[inside] = running[1:][inside] - counter.before
    counter.total = float(running[-1])
    return out


def difference(
    cumulated: FloatArray, segment_first: IntArray, first: int = 0, last: float = 0.0
) -> FloatArray:
    """Increments back from a cumulated angle; a segment's first increment is its value.

    `last` is the cumulated value of the sample before `first`.
    """
    previous = np.concatenate(([last], cumulated[:-1]))
    starts = segment_first == np.arange(first, first + cumulated.size)
    return np.asarray(np.where(starts, cumulated, cumulated - previous), dtype=np.float64)


def delay(
    signal: npt.NDArray[Any], samples: int, history: npt.NDArray[Any] | None = None
) -> tuple[npt.NDArray[Any], npt.NDArray[Any] | None]:
    """Delay by whole samples; also return the last `samples` inputs for the next chunk.

    Without a history the first value is held before the record starts.
    """
    if samples <= 0 or signal.size == 0:
        return signal, history
    if history is None:
        history = np.full(samples, signal[0], dtype=signal.dtype)
    joined = np.concatenate((history, signal))
    return joined[: signal.size], joined[signal.size :]


def time_tags(
    t_true: FloatArray,
    *,
    scale_factor_error: float,
    jitter: float,
    quantum: float,
    rng: np.random.Generator,
) -> FloatArray:
    """Time tag of each sample (5.4.6.2.1): clock rate error, jitter, then quantisation.

    The jitter is drawn uniform in +-jitter/2, so two consecutive datation errors (before
    quantisation) never differ by more than the jitter.
    """
    tags = t_true * (1.0 + scale_factor_error)
    if jitter > 0.0:
        tags = tags + rng.uniform(-0.5 * jitter, 0.5 * jitter, t_true.size)
    if quantum > 0.0:
        tags = np.floor(tags / quantum) * quantum
    return np.asarray(tags, dtype=np.float64)


def freeze(values: FloatArray, frozen: BoolArray, held: float | None = None) -> FloatArray:
    """Frozen output (3.2.15): inside each frozen run, repeat the last value before it.

    `held` is the value output just before these samples (the previous chunk's last); a run
    frozen from the very start of the record holds its first sample.
    """
    if not frozen.any():
        return values
    index = np.arange(values.size)
    last_good = np.maximum.accumulate(np.where(frozen, -1, index))
    before = float(values[0]) if held is None else held
    holding = np.where(last_good >= 0, values[np.maximum(last_good, 0)], before)
    return np.asarray(np.where(frozen, holding, values), dtype=np.float64)


def first_order_lag(target: FloatArray, dt: float, tau: float, initial: float) -> FloatArray:
    """y' = (target - y) / tau, exact for a target held over each step (self-heating)."""
    if tau <= 0.0:
        return target
    alpha = 1.0 - math.exp(-dt / tau)
    zi = np.array([(1.0 - alpha) * initial])
    out, _ = scipy.signal.lfilter([alpha], [1.0, -(1.0 - alpha)], target, zi=zi)
    return np.asarray(out, dtype=np.float64)
