"""Requirements that name an output read that output's records, and a stability keeps its
variation over time whatever the statistical interpretation of its limit.

The Astrix-120 FMM outputs 10 Hz increments, raw and through a 2nd-order Butterworth with
its -3 dB cut-off at 1.02 x 2 Hz; its raw integrate-and-dump output stays above -3 dB up
to the Nyquist frequency (sinc(0.4) = -2.1 dB at 4 Hz).
"""

from __future__ import annotations

import math

import pytest

from ecssgyro.verify.results import Results
from tests.verify.simulated import ARCSEC, run, simulate

PROFILES = {
    "static": "role: static\nsegments:\n  - {kind: static, duration: 1200 s}\n",
    "sines": "role: sine\nsegments:\n"
    + "".join(
        f"  - {{kind: sine, amplitude: 1 deg/s, frequency: {f} Hz, duration: 20 s}}\n"
        for f in (0.5, 1, 1.5, 2, 2.5, 3, 4)
    ),
}

SPEC = """\
outputs:
  - {name: raw, kind: increment, processing: raw}
  - {name: filtered, kind: increment, processing: filtered}
requirements:
  - {id: BW-FILTERED, metric: output.bandwidth, limit: 1 Hz, output: filtered}
  - {id: BW-RAW, metric: output.bandwidth, limit: 1 Hz, output: raw}
  - {id: Q-FILTERED, metric: output.quantisation, limit: 0.05 arcsec, output: filtered}
  - id: STABILITY
    metric: bias.stability
    limit: 0.00001 deg/h
    performance_type: peak-to-peak
    statistical_interpretation: ensemble
    period: 1000 s
    observation_time: 100 s
"""


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> Results:
    folder = tmp_path_factory.mktemp("named-output")
    campaign = simulate(folder, PROFILES, units=1, seed=11)
    return run(folder, SPEC, campaign)


def _files(results: Results, requirement: str) -> list[str]:
    return [r.file for r in results.requirement(requirement).records]


def test_bandwidth_of_the_filtered_output_is_the_filter_cut_off(results: Results) -> None:
    filtered = results.requirement("BW-FILTERED")
    assert _files(results, "BW-FILTERED")
    assert all(f.endswith("_filtered.npz") for f in _files(results, "BW-FILTERED"))
    assert filtered.measured is not None
    # against the table rate at the sample instants; read against the applied-rate column's
    # interval means, the gain read high by 1/sinc(pi f dt) and so did the cut-off
    assert filtered.measured.si == pytest.approx(2.04, rel=0.02)
    assert "table rate at the sample instants" in filtered.justification
    # the raw output's gain stays above -3 dB over every tested frequency
    raw = results.requirement("BW-RAW")
    assert all(f.endswith("_raw.npz") for f in _files(results, "BW-RAW"))
    assert raw.measured is not None and raw.measured.si >= 4.0 * (1 - 1e-9)


def test_quantisation_reads_the_named_output_and_finds_its_lsb(results: Results) -> None:
    found = results.requirement("Q-FILTERED")
    # Every axis's filtered output shows the 0.01 arcsec LSB of the counter it is differenced
    # from, Y and Z too, whose Earth-rate increments carry the counter's round-off (they read
    # 'no quantisation step' while the tolerance was 1e-12 of the value)
    assert "gave no analysis" not in found.justification
    assert _files(results, "Q-FILTERED") == [
        f"records/A120-001/static_{axis}_filtered.npz" for axis in "XYZ"
    ]
    assert found.measured is not None
    assert found.measured.si == pytest.approx(0.01 * ARCSEC, rel=1e-6)
    assert found.verdict == "compliant"  # 0.01 arcsec against 0.05 arcsec


def test_stability_of_one_unit_is_not_a_zero_peak_to_peak(results: Results) -> None:
    # An ensemble reading across one unit at each window gave a peak to peak of 0, so any
    # limit passed; the stability is the variation of each unit over time.
    stability = results.requirement("STABILITY")
    assert stability.measured is not None
    deg_per_h = math.pi / 180 / 3600
    # ARW 0.002 deg/sqrt(h) over 100 s windows: 0.012 deg/h per estimate, 12 windows
    assert 0.005 * deg_per_h < stability.measured.si < 0.2 * deg_per_h
    assert stability.verdict == "non-compliant"
