"""Which procedure verifies each metric: the one table the engine looks metrics up in.

It lives apart from `procedures` so that the families (one module each) import the shared
base without importing one another through the table.
"""

from __future__ import annotations

from collections.abc import Callable

from ecssgyro.verify.procedures import (
    _TERM_OF_METRIC,
    AdevTemplate,
    Bandwidth,
    BiasOverT,
    BiasRepeatabilityEnvironment,
    DataQuantisation,
    FalseAlarms,
    NoiseCoefficient,
    Procedure,
    ScaleFactor,
)
from ecssgyro.verify.procedures_alignment import alignment_procedures
from ecssgyro.verify.procedures_filter import FILTER_PROCEDURES
from ecssgyro.verify.procedures_health import HEALTH_PROCEDURES
from ecssgyro.verify.procedures_noise import NOISE_PROCEDURES
from ecssgyro.verify.procedures_scale_factor import SCALE_FACTOR_PROCEDURES
from ecssgyro.verify.procedures_stability import STABILITY_PROCEDURES
from ecssgyro.verify.procedures_switch_on import SWITCH_ON_PROCEDURES
from ecssgyro.verify.procedures_thermal import THERMAL_PROCEDURES
from ecssgyro.verify.procedures_timing import TIMING_PROCEDURES

PROCEDURES: dict[str, Callable[[], Procedure]] = {
    **{metric: NoiseCoefficient for metric in _TERM_OF_METRIC},
    "noise.adev-template": AdevTemplate,
    "bias.compensated": lambda: BiasOverT(True),
    "bias.uncompensated": lambda: BiasOverT(False),
    "bias.repeatability.mechanical": lambda: BiasRepeatabilityEnvironment("mechanical"),
    "bias.repeatability.thermal-vacuum": lambda: BiasRepeatabilityEnvironment("thermal-vacuum"),
    "bias.repeatability.irradiation": lambda: BiasRepeatabilityEnvironment("irradiation"),
    "scale-factor.compensated": lambda: ScaleFactor(True),
    "scale-factor.uncompensated": lambda: ScaleFactor(False),
    "scale-factor.non-linearity": lambda: ScaleFactor(None, non_linearity=True),
    "scale-factor.low-rate-non-linearity": lambda: ScaleFactor(None, non_linearity=True),
    "output.bandwidth": Bandwidth,
    "failure-detection.false-alarm": FalseAlarms,
    "output.quantisation": DataQuantisation,
    **alignment_procedures(),
    **SWITCH_ON_PROCEDURES,
    **THERMAL_PROCEDURES,
    **TIMING_PROCEDURES,
    **FILTER_PROCEDURES,
    **NOISE_PROCEDURES,
    **HEALTH_PROCEDURES,
    **SCALE_FACTOR_PROCEDURES,
    **STABILITY_PROCEDURES,
}
