"""Performance types, interpretations and confidence bounds (5.1, 5.1.2a)."""

from __future__ import annotations

import numpy as np
import pytest

from ecssgyro.core.errors import AnalysisError
from ecssgyro.verify.statistics import assess, performance_value


def test_simple_types() -> None:
    values = [1.0, -3.0, 2.0]
    assert performance_value(values, "max").value == 3.0
    assert performance_value(values, "peak-to-peak").value == 5.0
    assert performance_value(values, "1-sigma").value == pytest.approx(
        float(np.std(values, ddof=1))
    )


def test_few_samples_fall_back_to_gaussian_and_say_why() -> None:
    bound = performance_value([1.0, 2.0, 3.0, 4.0, 5.0], "95%")
    assert "Gaussian" in bound.method and "needs 20" in bound.reason
    assert bound.value == pytest.approx(3.0 + 2.0 * 1.5811388, rel=1e-6)


def test_distribution_free_with_many_samples() -> None:
    values = np.random.default_rng(0).standard_normal(20_000)
    bound = performance_value(values, "95%")
    assert bound.method.startswith("distribution-free")
    assert bound.value == pytest.approx(1.96, abs=0.05)


def test_distribution_free_with_confidence_needs_n_samples() -> None:
    # The maximum of n values bounds the 95 % quantile with confidence 1 - 0.95^n: n >= 45 for 90 %.
    values = np.linspace(0.1, 1.0, 45)
    bound = performance_value(values, "95%", method="distribution-free", confidence=0.9)
    assert bound.value == pytest.approx(1.0)
    with pytest.raises(AnalysisError, match="needs 45"):
        performance_value(values[:44], "95%", method="distribution-free", confidence=0.9)


def test_gaussian_tolerance_factor_matches_nist_table() -> None:
    # NIST/SEMATECH e-Handbook 7.2.6.3: two-sided k for n = 10, p = 0.95, 95 % confidence = 3.379.
    values = np.array([-1.0, 1.0] * 5)
    sigma = float(np.std(values, ddof=1))
    bound = performance_value(values, "95%", method="gaussian", confidence=0.95)
    assert bound.value / sigma == pytest.approx(3.379, abs=0.01)


def test_worst_case_sensor_decides_temporal() -> None:
    sensors = [[1.0, 1.2, 0.9], [0.5, 3.0, 0.4]]
    result = assess(sensors, 2.0, "max", "temporal")
    assert result.worst_group == 1 and result.value == 3.0 and not result.compliant
    assert result.margin == pytest.approx(-1.0)


def test_ensemble_and_mixed() -> None:
    sensors = [[1.0, 2.0], [3.0, 2.5]]
    ensemble = assess(sensors, 3.0, "peak-to-peak", "ensemble")
    assert [g.value for g in ensemble.groups] == [2.0, 0.5]
    mixed = assess(sensors, 3.0, "peak-to-peak", "mixed")
    assert mixed.value == 2.0 and mixed.compliant
    with pytest.raises(AnalysisError, match="same time points"):
        assess([[1.0], [1.0, 2.0]], 1.0, "max", "ensemble")


def test_unknown_names() -> None:
    with pytest.raises(AnalysisError, match="performance type"):
        performance_value([1.0], "2-sigma")
    with pytest.raises(AnalysisError, match="interpretation"):
        assess([[1.0]], 1.0, "max", "spatial")
