"""Earth rotation seen by a gyro axis (5.2g): it is an input rate of every static test and
enters every bias, scale factor and misalignment estimate.

Frames: the local level frame is East-North-Up (ENU). The Earth rate vector at geodetic
latitude phi is Omega_E (0, cos phi, sin phi) in ENU, so a static axis with ENU unit vector u
sees Omega_E (u_N cos phi + u_U sin phi). Azimuth is counted from North towards East,
elevation up from the horizontal plane. Angles in rad, rates in rad/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ecssgyro.analysis.common import as_array
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.constants import EARTH_RATE
from ecssgyro.core.errors import AnalysisError
from ecssgyro.core.frames import NAMED_DIRECTIONS


def earth_rate_enu(latitude: float) -> FloatArray:
    """The Earth rotation vector in the local ENU frame at `latitude` (rad), rad/s (5.2g)."""
    _check_latitude(latitude)
    return EARTH_RATE * np.array([0.0, math.cos(latitude), math.sin(latitude)])


def named_direction(name: str) -> FloatArray:
    """ENU unit vector of up/down/north/south/east/west."""
    key = name.strip().lower()
    if key not in NAMED_DIRECTIONS:
        raise AnalysisError(
            f"unknown direction '{name}'",
            hint="use one of " + ", ".join(NAMED_DIRECTIONS) + ", or an ENU vector",
        )
    return np.array(NAMED_DIRECTIONS[key])


def direction_from_azimuth_elevation(azimuth: float, elevation: float) -> FloatArray:
    """ENU unit vector of an axis at `azimuth` (from North towards East) and `elevation`."""
    return np.array(
        [
            math.sin(azimuth) * math.cos(elevation),
            math.cos(azimuth) * math.cos(elevation),
            math.sin(elevation),
        ]
    )


def unit_vector(axis: npt.ArrayLike | str) -> FloatArray:
    """An axis given as a name or an ENU vector (any length but zero), normalised."""
    if isinstance(axis, str):
        return named_direction(axis)
    vector = as_array(axis, "axis")
    if vector.shape != (3,):
        raise AnalysisError(f"an axis has three ENU components, got {vector.shape[0]}")
    norm = float(np.linalg.norm(vector))
    if norm == 0.0:
        raise AnalysisError("the axis vector is zero", hint="give a direction, e.g. [0, 0, 1]")
    return vector / norm


@dataclass(frozen=True)
class EarthRateProjection:
    """Earth rate on one axis, with the uncertainty from latitude and pointing knowledge."""

    estimate: float
    uncertainty: float
    axis_enu: FloatArray
    latitude: float
    latitude_uncertainty: float
    pointing_uncertainty: float


def earth_rate_on_axis(
    axis: npt.ArrayLike | str,
    latitude: float,
    *,
    latitude_uncertainty: float = 0.0,
    pointing_uncertainty: float = 0.0,
) -> EarthRateProjection:
    """Earth rate along a static input axis (5.2g).

    `pointing_uncertainty` is the half-cone knowledge of the axis direction (rad); its effect
    is bounded by the Earth rate component perpendicular to the axis.
    """
    u = unit_vector(axis)
    omega = earth_rate_enu(latitude)
    along = float(u @ omega)
    perpendicular = math.sqrt(max(EARTH_RATE**2 - along**2, 0.0))
    d_latitude = EARTH_RATE * (-u[1] * math.sin(latitude) + u[2] * math.cos(latitude))
    uncertainty = math.hypot(
        d_latitude * latitude_uncertainty, perpendicular * pointing_uncertainty
    )
    return EarthRateProjection(
        estimate=along,
        uncertainty=uncertainty,
        axis_enu=u,
        latitude=latitude,
        latitude_uncertainty=latitude_uncertainty,
        pointing_uncertainty=pointing_uncertainty,
    )


def rotate_about(vector: FloatArray, axis: FloatArray, angle: FloatArray) -> FloatArray:
    """Rodrigues rotation of `vector` about unit `axis` by each `angle`; shape (n, 3)."""
    c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
    cross = np.cross(axis, vector)
    dot = float(axis @ vector)
    return vector * c + cross * s + axis * dot * (1.0 - c)


@dataclass(frozen=True)
class TableEarthRate:
    """Earth rate on a gyro axis carried by a motion table (5.2g, 5.4.4.3 note 2).

    `on_sensing_axis` holds the projection at each table angle; `mean_over_revolutions` is
    what remains after whole revolutions: the part along the table axis times the cosine
    between the sensing axis and the table axis.
    """

    on_sensing_axis: FloatArray
    mean_over_revolutions: float
    along_table_axis: float
    table_axis_enu: FloatArray
    sensing_axis_at_zero_enu: FloatArray
    latitude: float


def earth_rate_on_table(
    table_axis: npt.ArrayLike | str,
    sensing_axis_at_zero: npt.ArrayLike | str,
    latitude: float,
    table_angle: npt.ArrayLike = 0.0,
) -> TableEarthRate:
    """Earth rate seen by a sensing axis that turns with the table (angle in rad) (5.2g)."""
    k = unit_vector(table_axis)
    u0 = unit_vector(sensing_axis_at_zero)
    angles = as_array(table_angle, "table_angle")
    omega = earth_rate_enu(latitude)
    sensing = rotate_about(u0, k, angles)
    along_table = float(k @ omega)
    return TableEarthRate(
        on_sensing_axis=sensing @ omega,
        mean_over_revolutions=along_table * float(k @ u0),
        along_table_axis=along_table,
        table_axis_enu=k,
        sensing_axis_at_zero_enu=u0,
        latitude=latitude,
    )


def _check_latitude(latitude: float) -> None:
    if not -math.pi / 2 <= latitude <= math.pi / 2:
        raise AnalysisError(
            f"latitude {math.degrees(latitude):.6g} deg is outside [-90, 90] deg",
            hint="give the test site latitude, e.g. 43.6deg",
        )
