"""The bias terms of the environment (5.4.2.2.6, 5.5f10) and the ageing of the alignment.

- magnetic field: b = k_B . B, with k_B a vector per sensing axis in the reference frame and B
  the flux density the profile's Helmholtz coil applies in each segment;
- specific force: b = k_g . f + sum_i k_gg,i f_i^2, with f the gravity reaction in the
  reference frame (`profiles.render(..., gravity=True)`); the squared terms are the same in
  two opposite positions, so a multi-position test reads k_g free of them;
- micro-vibration: its lines of acceleration a(t) along a direction d rectify into a bias
  (k_vr + sum_i k_gg,i d_i^2) <a^2>, <a^2> the mean square of the lines. Only this mean part is
  modelled: the oscillating response at the line frequencies (tens to hundreds of Hz) lies
  above the output band, and sampling it on the internal grid would alias it;
- ageing: each misalignment projection drifts by a rate times the record's `elapsed` date;
- reference cube: where the profile measures the mounting on the unit's cube, the true
  mounting is the declared one turned by a small rotation drawn for the record, so that
  dated alignment measurements scatter as a bench's do.

Every term is zero unless the model sets it, and then adds nothing to the chain (the records
of a model without them stay byte-identical).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.spatial.transform import Rotation

from ecssgyro.core.arrays import FloatArray
from ecssgyro.sim.chain import transform
from ecssgyro.sim.ensemble import AxisParameters, UnitParameters
from ecssgyro.sim.profiles import Profile, Rendered


def needs_gravity(unit: UnitParameters) -> bool:
    """Whether any axis of the unit feels the specific force (the render then computes it)."""
    return any(any(a.g_sensitivity) or any(a.g_squared_sensitivity) for a in unit.axes)


def segment_fields(profile: Profile) -> FloatArray:
    """Flux density of each segment in the reference frame, (segments, 3), T."""
    return np.array(
        [
            [0.0, 0.0, 0.0]
            if segment.magnetic_field is None
            else [component.si for component in segment.magnetic_field]
            for segment in profile.segments
        ]
    )


def segment_vibration(profile: Profile) -> FloatArray:
    """Mean square micro-vibration acceleration of each segment along the reference frame's
    X, Y and Z, (segments, 3), (m/s^2)^2."""
    rows = []
    for segment in profile.segments:
        vibration = segment.microvibration
        if vibration is None:
            rows.append([0.0, 0.0, 0.0])
        else:
            rows.append(list(vibration.mean_square() * np.square(vibration.direction)))
    return np.array(rows)


def environment_bias(
    params: AxisParameters, profile: Profile, bench: Rendered
) -> FloatArray | float:
    """Bias of one axis from the magnetic field, the specific force and micro-vibration."""
    if not params.has_environment_terms():
        return 0.0
    bias = np.zeros(bench.t.size)
    magnetic = np.array(params.magnetic_sensitivity)
    if magnetic.any():
        bias += (segment_fields(profile) @ magnetic)[bench.segment_index]
    linear, squared = np.array(params.g_sensitivity), np.array(params.g_squared_sensitivity)
    if linear.any() or squared.any():
        force = bench.specific_force
        if force is None:
            raise ValueError("the specific force was not rendered (render(..., gravity=True))")
        for i in range(3):
            bias += (linear[i] + squared[i] * force[i]) * force[i]
    vibration = segment_vibration(profile)
    if vibration.any():
        rectified = vibration @ squared + params.microvibration_rectification * vibration.sum(1)
        bias += rectified[bench.segment_index]
    return bias


def aged_misalignment(params: AxisParameters, profile: Profile) -> tuple[float, float]:
    """The misalignment projections at the record's date: drawn value plus ageing drift."""
    if profile.elapsed is None or not (params.ageing_drift_x or params.ageing_drift_y):
        return params.misalignment_x, params.misalignment_y
    elapsed = profile.elapsed.si
    return (
        params.misalignment_x + params.ageing_drift_x * elapsed,
        params.misalignment_y + params.ageing_drift_y * elapsed,
    )


def mounting_error(profile: Profile, rng: np.random.Generator) -> FloatArray | None:
    """The rotation from the declared mounting to the true one (its matrix, columns: the
    true reference axes in declared coordinates), or None without a cube error."""
    cube = profile.reference_cube
    if cube is None or cube.measurement_error.si == 0.0:
        return None
    angles = rng.standard_normal(3) * cube.measurement_error.si
    return np.asarray(Rotation.from_rotvec(angles).as_matrix(), dtype=np.float64)


def remount(bench: Rendered, rotation: FloatArray) -> Rendered:
    """The bench's vectors in the true reference frame: rotated by the mounting error."""
    to_true = rotation.T
    force = bench.specific_force
    return replace(
        bench,
        omega_ref=transform(to_true, bench.omega_ref),
        specific_force=None if force is None else transform(to_true, force),
    )
