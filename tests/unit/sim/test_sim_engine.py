"""The whole chain on noiseless or simple cases whose outputs have closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest
from _sim_helpers import model, oadev, profile

from ecssgyro.sim.engine import simulate
from ecssgyro.sim.ensemble import draw_unit
from ecssgyro.sim.modes import Health, Mode

EARTH = 7.292115e-5
DEG_H = math.pi / 180 / 3600
LAT = math.radians(45.0)


def run(m, p, seed=0, case="nominal"):  # type: ignore[no-untyped-def]
    unit = draw_unit(m, 1, seed, case)
    return {(o.axis, o.path): o for o in simulate(m, p, unit, seed)}


def test_static_z_up_reads_vertical_earth_rate_with_bias_and_sf() -> None:
    m = model(bias={"value": "0.5 deg/h"}, scale_factor={"error": "1000 ppm"})
    out = run(m, profile([{"kind": "static", "duration": "100 s"}]))[("Z", "raw")]
    expected = EARTH * math.sin(LAT) / (1 + 1e-3) + 0.5 * DEG_H
    assert out.rate.mean() == pytest.approx(expected, rel=1e-9)
    assert out.valid.all() and not out.health.any()
    assert set(out.mode.tolist()) == {Mode.MEASUREMENT}
    assert out.rate.size == 1000
    assert out.reference_time[:2].tolist() == pytest.approx([0.1, 0.2])


def test_orientation_east_axis_sees_no_earth_rate_north_sees_horizontal() -> None:
    m = model(axes=[{"name": "E", "direction": [1, 0, 0]}, {"name": "N", "direction": [0, 1, 0]}])
    out = run(m, profile([{"kind": "static", "duration": "10 s"}]))
    assert abs(out[("E", "raw")].rate.mean()) < 1e-18
    assert out[("N", "raw")].rate.mean() == pytest.approx(EARTH * math.cos(LAT), rel=1e-12)


def test_misalignment_couples_the_table_rate() -> None:
    """X axis, table about up: a 1 mrad projection on the SRF's Y (here up) reads the table
    rate times 1e-3; over whole revolutions the horizontal Earth rate averages out."""
    from ecssgyro.sim import chain

    nominal = np.array([1.0, 0.0, 0.0])
    _, srf_y = chain.srf_basis(nominal)
    assert srf_y == pytest.approx([0.0, 0.0, 1.0])
    m = model(axes=[{"name": "X", "direction": [1, 0, 0]}], alignment={"misalignment_y": "1 mrad"})
    p = profile([{"kind": "rate", "rate": "10 deg/s", "revolutions": 2}], role="motion-table")
    out = run(m, p)[("X", "raw")]
    vertical = math.radians(10.0) + EARTH * math.sin(LAT)
    assert out.rate.mean() == pytest.approx(1e-3 * vertical, rel=1e-5)


def test_rate_steps_whole_revolutions_give_sf_error_and_nonlinearity() -> None:
    m = model(scale_factor={"error": "200 ppm", "non_linearity": "50 ppm", "asymmetry": "20 ppm"})
    p = profile(
        [{"kind": "steps", "rates": ["10 deg/s", "-10 deg/s", "50 deg/s"], "revolutions": 1}],
        role="motion-table",
    )
    out = run(m, p)[("Z", "raw")]
    applied = np.radians(out.applied_rate * 180 / math.pi)
    for rate in (10.0, -10.0, 50.0):
        inside = np.isclose(out.applied_rate, math.radians(rate))
        w = math.radians(rate)
        eps = 200e-6 + 50e-6 * abs(w) / math.radians(100) + 10e-6 * math.copysign(1, w)
        measured = out.increment[inside].sum() / (inside.sum() * 0.1)
        # vertical Earth rate adds on Z; the table rate is along Z
        assert measured == pytest.approx((w + EARTH * math.sin(LAT)) / (1 + eps), rel=2e-7)
    assert applied.size == out.rate.size


def test_deadband_blanks_small_rates() -> None:
    m = model(deadband={"width": "1 deg/s"})
    p = profile(
        [
            {"kind": "rate", "rate": "0.5 deg/s", "duration": "10 s"},
            {"kind": "rate", "rate": "2 deg/s", "duration": "10 s"},
        ],
        role="motion-table",
    )
    out = run(m, p)[("Z", "raw")]
    assert not out.rate[:99].any()
    assert out.rate[101:].mean() == pytest.approx(math.radians(2) + EARTH * math.sin(LAT), rel=1e-9)


def test_saturation_clips_flags_and_invalidates() -> None:
    m = model(input_range="20 deg/s")
    p = profile([{"kind": "rate", "rate": "30 deg/s", "duration": "5 s"}], role="motion-table")
    out = run(m, p)[("Z", "raw")]
    assert out.rate == pytest.approx(np.full(50, math.radians(20)))
    assert (out.health & Health.SATURATION).all()
    assert not out.valid.any()


def test_quantised_increments_keep_total_angle_within_one_lsb() -> None:
    m = model(output={"angle_lsb": "1 arcsec"}, noise={"arw": "0.1 deg/sqrt(h)"})
    p = profile([{"kind": "rate", "rate": "0.37 deg/s", "duration": "600 s"}], role="motion-table")
    unit = draw_unit(m, 1, 0, "nominal")
    out = {o.path: o for o in simulate(m, p, unit, 0)}["raw"]
    lsb = math.radians(1 / 3600)
    assert np.allclose(out.increment / lsb, np.round(out.increment / lsb), atol=1e-6)
    # same seed without quantisation: the exact cumulated angle
    exact_model = model(noise={"arw": "0.1 deg/sqrt(h)"})
    exact = {
        o.path: o for o in simulate(exact_model, p, draw_unit(exact_model, 1, 0, "nominal"), 0)
    }["raw"]
    assert (
        np.max(np.abs(np.cumsum(out.increment) - np.cumsum(exact.increment))) <= 0.5 * lsb + 1e-15
    )


def test_noise_through_the_chain_keeps_arw() -> None:
    m = model(noise={"arw": "0.15 deg/sqrt(h)"}, output={"sample_rate": "100 Hz"})
    p = profile([{"kind": "static", "duration": "3000 s"}])
    out = run(m, p, seed=3)
    arw = 0.15 * math.pi / 180 / 60
    for path in ("raw", "filtered"):
        rate = out[("Z", path)].rate
        assert oadev(rate, 0.01, 100) == pytest.approx(arw, rel=0.06), path


def test_filtered_path_attenuates_above_fr() -> None:
    m = model(output={"sample_rate": "100 Hz"}, anti_aliasing={"filter_frequency": "5 Hz"})
    p = profile(
        [{"kind": "sine", "amplitude": "1 deg/s", "frequency": "20 Hz", "duration": "10 s"}],
        role="sine",
    )
    out = run(m, p)
    filtered = out[("Z", "filtered")].rate - EARTH * math.sin(LAT)
    # 20 Hz = 4 Fr/1.02: a 2nd-order Butterworth gives about -24 dB.
    assert np.std(filtered[100:]) * math.sqrt(2) < 0.1 * math.radians(1)
    low = run(
        m,
        profile(
            [{"kind": "sine", "amplitude": "1 deg/s", "frequency": "0.2 Hz", "duration": "20 s"}],
            role="sine",
        ),
    )
    amplitude = np.std(low[("Z", "filtered")].rate[50:]) * math.sqrt(2)
    assert amplitude == pytest.approx(math.radians(1), rel=0.02)


def test_switch_on_cycle_modes_validity_and_counter_restart() -> None:
    m = model(
        output={"type": "cumulated_increment"},
        start_up={"start_up_duration": "2 s", "warm_up_duration": "10 s"},
    )
    p = profile(
        [{"kind": "static", "duration": "60 s"}],
        start="switch-on",
        commands=[{"at": "20 s", "command": "power_off"}, {"at": "30 s", "command": "power_on"}],
        role="switch-on",
    )
    out = run(m, p)[("Z", "raw")]
    t = out.reference_time
    assert (out.mode[t <= 2.0] == Mode.START_UP).all()
    assert (out.mode[(t > 2.05) & (t <= 10)] == Mode.WARM_UP).all()
    assert (out.mode[(t > 10.05) & (t <= 20)] == Mode.MEASUREMENT).all()
    assert (out.mode[(t > 20.05) & (t <= 30)] == Mode.OFF).all()
    assert (out.mode[(t > 30.05) & (t <= 32)] == Mode.START_UP).all()
    assert out.valid[(t > 2.05) & (t <= 20)].all()
    assert not out.valid[(t <= 2.0) | ((t > 20.05) & (t <= 32))].any()
    # the cumulated counter restarts at the second switch-on
    rate = EARTH * math.sin(LAT)
    second = t > 32.05
    assert out.cumulated[second][0] < 0.2 * rate * 2
    # counted from the end of the second start-up (the output is zero during start-up)
    assert out.cumulated[-1] == pytest.approx(rate * (60 - 32), rel=1e-6)


def test_warm_up_transient_decays_exponentially() -> None:
    m = model(
        start_up={
            "start_up_duration": "1 s",
            "warm_up_duration": "100 s",
            "warm_up_bias_transient": "10 deg/h",
        }
    )
    out = run(m, profile([{"kind": "static", "duration": "300 s"}], start="switch-on"))[
        ("Z", "raw")
    ]
    t = out.reference_time
    excess = out.rate - EARTH * math.sin(LAT)
    tau = 100 / 5
    at = [20.0, 50.0, 100.0]
    for when in at:
        k = round(when * 10) - 1
        assert excess[k] == pytest.approx(10 * DEG_H * math.exp(-(t[k] - 0.05) / tau), rel=0.01)


def test_thermal_sensitivity_and_compensation_with_temperature_error() -> None:
    """Uncompensated: bT (T - Tref). Compensated: residual bT_c (T - Tref) - bT * error."""
    base = {
        "temperature_sensitivity": "0.1 deg/h/degC",
        "compensated_value": "0 deg/h",
        "compensated_temperature_sensitivity": "0.001 deg/h/degC",
    }
    p = profile([{"kind": "static", "duration": "10 s"}], temperature="40 degC")
    raw = run(model(bias=base), p)[("Z", "raw")]
    assert raw.rate.mean() - EARTH * math.sin(LAT) == pytest.approx(20 * 0.1 * DEG_H, rel=1e-9)
    comp_model = model(
        bias=base,
        compensation={"enabled": True},
        temperature={"measurement_bias": "0.5 delta_degC"},
    )
    comp = run(comp_model, p)[("Z", "raw")]
    expected = 20 * 0.001 * DEG_H - 0.1 * DEG_H * 0.5
    assert comp.rate.mean() - EARTH * math.sin(LAT) == pytest.approx(expected, rel=1e-9)
    assert comp.temperature.mean() == pytest.approx(273.15 + 40.5)


def test_thermal_ramp_gradient_sensitivity() -> None:
    m = model(bias={"temperature_gradient_sensitivity": "0.01 deg/h/(degC/min)"})
    p = profile(
        [{"kind": "static", "duration": "1200 s"}],
        role="thermal-ramp",
        thermal=[
            {"plateau": "20 degC", "duration": "300 s"},
            {"ramp_to": "30 degC", "rate": "2 delta_degC/min"},
        ],
    )
    out = run(m, p)[("Z", "raw")]
    excess = out.rate - EARTH * math.sin(LAT)
    t = out.reference_time
    assert excess[(t > 400) & (t < 500)].mean() == pytest.approx(0.02 * DEG_H, rel=1e-6)
    assert abs(excess[t < 290].mean()) < 1e-15


def test_invalid_data_leave_the_cumulated_counter_intact() -> None:
    m = model(output={"type": "cumulated_increment"})
    clean = profile([{"kind": "static", "duration": "20 s"}])
    broken = profile(
        [{"kind": "static", "duration": "20 s"}],
        role="failure",
        failures=[{"at": "5 s", "failure": "invalid", "duration": "2 s"}],
    )
    a, b = run(m, clean)[("Z", "raw")], run(m, broken)[("Z", "raw")]
    t = a.reference_time
    assert not np.allclose(a.cumulated[(t > 5.05) & (t <= 7)], b.cumulated[(t > 5.05) & (t <= 7)])
    assert np.array_equal(a.cumulated[t > 7.05], b.cumulated[t > 7.05])


def test_failures_frozen_invalid_health_and_degraded() -> None:
    m = model(noise={"arw": "0.1 deg/sqrt(h)"})
    p = profile(
        [{"kind": "static", "duration": "100 s"}],
        role="failure",
        failures=[
            {"at": "10 s", "failure": "frozen", "duration": "5 s"},
            {"at": "30 s", "failure": "invalid", "duration": "5 s"},
            {"at": "50 s", "failure": "health", "duration": "5 s", "bits": ["MEMORY"]},
            {"at": "70 s", "failure": "degraded", "duration": "10 s", "noise_factor": 50},
            {"at": "90 s", "failure": "frozen", "duration": "5 s", "detected": False},
        ],
    )
    out = run(m, p)[("Z", "raw")]
    t = out.reference_time
    frozen = (t > 10.05) & (t <= 15)
    assert np.unique(out.increment[frozen]).size == 1
    assert (out.health[frozen] & Health.FROZEN).all() and not out.valid[frozen].any()
    invalid = (t > 30.05) & (t <= 35)
    assert (out.health[invalid] & Health.INVALID_DATA).all() and not out.valid[invalid].any()
    assert np.abs(out.rate[invalid]).max() > 100 * np.abs(out.rate[~invalid]).max()
    memory = (t > 50.05) & (t <= 55)
    assert (out.health[memory] == Health.MEMORY).all() and not out.valid[memory].any()
    degraded = (t > 70.05) & (t <= 80)
    assert np.std(out.rate[degraded]) > 20 * np.std(out.rate[(t > 60) & (t < 70)])
    silent = (t > 90.05) & (t <= 95)
    assert np.unique(out.increment[silent]).size == 1
    assert out.valid[silent].all() and not out.health[silent].any()  # undetected


def test_stimulation_only_in_test_mode() -> None:
    m = model()
    p = profile(
        [{"kind": "static", "duration": "60 s"}],
        role="stimulation",
        commands=[{"at": "20 s", "command": "test"}, {"at": "40 s", "command": "measurement"}],
        stimulation=[{"start": "10 s", "duration": "40 s", "amplitude": "100 deg/h"}],
    )
    out = run(m, p)[("Z", "raw")]
    t = out.reference_time
    excess = out.rate - EARTH * math.sin(LAT)
    assert excess[(t > 21) & (t < 39)] == pytest.approx(100 * DEG_H, rel=1e-9)
    assert abs(excess[(t > 11) & (t < 19)]).max() < 1e-15
    assert (out.mode[(t > 21) & (t < 39)] == Mode.TEST).all()
    # the stimulated output is flagged invalid unless the model says otherwise
    assert not out.valid[(t > 21) & (t < 39)].any() and out.valid[t < 19].all()
    flagged = run(model(start_up={"test_output_valid": True}), p)[("Z", "raw")]
    assert flagged.valid[(t > 21) & (t < 39)].all()


def test_environment_step_shifts_bias_by_repeatability_draw() -> None:
    m = model(bias={"environment_repeatability": "1 deg/h"})
    after = profile(
        [{"kind": "static", "duration": "10 s"}],
        name="after",
        environment={"label": "vibration", "phase": "after"},
        role="environment",
    )
    before = profile(
        [{"kind": "static", "duration": "10 s"}],
        name="before",
        environment={"label": "vibration", "phase": "before"},
        role="environment",
    )
    shift = run(m, after)[("Z", "raw")].rate.mean() - run(m, before)[("Z", "raw")].rate.mean()
    assert 1e-4 * DEG_H < abs(shift) < 5 * DEG_H
    again = run(m, after)[("Z", "raw")].rate.mean() - run(m, before)[("Z", "raw")].rate.mean()
    assert again == shift


def test_delay_shifts_the_output() -> None:
    p = profile(
        [
            {"kind": "static", "duration": "5 s"},
            {"kind": "rate", "rate": "1 deg/s", "duration": "5 s"},
        ],
        role="motion-table",
    )
    plain = run(model(), p)[("Z", "raw")].rate
    late = run(model(timing={"delay": "0.3 s"}), p)[("Z", "raw")].rate
    assert late[53:] == pytest.approx(plain[50:-3], rel=1e-12)


def test_datation_in_the_outputs() -> None:
    m = model(
        timing={
            "time_tag_quantisation": "1 ms",
            "time_tag_jitter": "2 ms",
            "time_tag_scale_factor_error": "100 ppm",
        }
    )
    out = run(m, profile([{"kind": "static", "duration": "100 s"}]))[("Z", "raw")]
    err = out.time_tag - out.reference_time * (1 + 1e-4)
    assert np.abs(np.diff(err)).max() <= 3e-3 + 1e-12
    assert np.allclose(out.time_tag * 1000, np.round(out.time_tag * 1000), atol=1e-6)


def test_same_seed_same_outputs_other_seed_differs() -> None:
    m = model(
        noise={
            "arw": "0.1 deg/sqrt(h)",
            "bias_instability": "0.5 deg/h",
            "rrw": "0.1 deg/h/sqrt(h)",
        },
        bias={"value": {"nominal": "0 deg/h", "spread": "1 deg/h"}},
    )
    p = profile([{"kind": "static", "duration": "100 s"}])
    a = run(m, p, seed=7, case="ensemble")[("Z", "raw")]
    b = run(m, p, seed=7, case="ensemble")[("Z", "raw")]
    c = run(m, p, seed=8, case="ensemble")[("Z", "raw")]
    assert np.array_equal(a.increment, b.increment) and np.array_equal(a.time_tag, b.time_tag)
    assert not np.array_equal(a.increment, c.increment)


def test_profile_checked_against_the_model() -> None:
    from ecssgyro.core.errors import UsageError

    m = model()
    typo = profile(
        [{"kind": "static", "duration": "10 s"}],
        failures=[{"at": "1 s", "failure": "frozen", "axis": "z"}],
    )
    with pytest.raises(UsageError, match="axis 'z'"):
        run(m, typo)
    with pytest.raises(UsageError, match="less than one output sample"):
        run(m, profile([{"kind": "static", "duration": "0.05 s"}]))


@pytest.mark.parametrize("output_type", ["increment", "cumulated_increment", "rate"])
def test_chunked_generation_equals_one_shot(output_type: str) -> None:
    """Every stateful stage carried across chunks: the record does not depend on the cuts."""
    m = model(
        axes=[{"name": "X", "direction": [1, 0, 0]}, {"name": "Z", "direction": [0, 0, 1]}],
        output={"type": output_type, "angle_lsb": "0.01 arcsec"},
        noise={
            "arw": "0.1 deg/sqrt(h)",
            "bias_instability": "0.5 deg/h",
            "awn": "0.5 arcsec",
            "rrw": "0.2 deg/h/sqrt(h)",
            "rate_ramp": "0.01 deg/h/h",
        },
        bias={
            "value": "1 deg/h",
            "temperature_sensitivity": "0.1 deg/h/degC",
            "temperature_gradient_sensitivity": "0.05 deg/h/(degC/min)",
            "switch_on_repeatability": "0.5 deg/h",
            "environment_repeatability": "0.3 deg/h",
        },
        alignment={"environment_repeatability": "20 arcsec"},
        timing={"delay": "0.23 s", "time_tag_jitter": "1 ms", "time_tag_quantisation": "0.1 ms"},
        temperature={
            "self_heating": "4 delta_degC",
            "measurement_noise": "0.1 delta_degC",
            "quantisation": "0.01 delta_degC",
        },
        start_up={
            "start_up_duration": "2 s",
            "warm_up_duration": "30 s",
            "warm_up_bias_transient": "5 deg/h",
            "start_up_output": "transient",
            "start_up_transient": "1 deg/s",
        },
    )
    p = profile(
        [
            {"kind": "static", "duration": "40 s"},
            {"kind": "steps", "rates": ["5 deg/s", "-5 deg/s"], "revolutions": 1, "rest": "3 s"},
            {
                "kind": "sweep",
                "amplitude": "2 deg/s",
                "f_start": "0.1 Hz",
                "f_stop": "2 Hz",
                "duration": "30 s",
            },
        ],
        start="switch-on",
        role="failure",
        thermal=[
            {"plateau": "20 degC", "duration": "50 s"},
            {"ramp_to": "30 degC", "rate": "10 delta_degC/min"},
        ],
        commands=[
            {"at": "60 s", "command": "test"},
            {"at": "70 s", "command": "measurement"},
            {"at": "90 s", "command": "reset"},
            {"at": "110 s", "command": "power_off"},
            {"at": "113 s", "command": "power_on"},
        ],
        stimulation=[
            {
                "start": "62 s",
                "duration": "5 s",
                "kind": "sine",
                "amplitude": "10 deg/h",
                "frequency": "0.5 Hz",
            }
        ],
        failures=[
            {"at": "45 s", "failure": "frozen", "duration": "3 s"},
            {"at": "50 s", "failure": "invalid", "duration": "1 s", "axis": "X"},
            {"at": "75 s", "failure": "degraded", "duration": "4 s", "bias_shift": "2 deg/h"},
            {"at": "120 s", "failure": "health", "duration": "2 s", "bits": ["MEMORY"]},
        ],
        environment_steps=[{"at": "80 s", "environment": "shock"}],
    )
    unit = draw_unit(m, 1, 4, "nominal")
    whole = simulate(m, p, unit, 4)
    for chunk in (29, 500):
        cut = simulate(m, p, unit, 4, chunk=chunk)
        for a, b in zip(whole, cut, strict=True):
            for name in (
                "time_tag",
                "increment",
                "cumulated",
                "valid",
                "health",
                "mode",
                "temperature",
                "applied_rate",
                "reference_time",
            ):
                assert np.array_equal(getattr(a, name), getattr(b, name)), (
                    chunk,
                    a.axis,
                    a.path,
                    name,
                )
