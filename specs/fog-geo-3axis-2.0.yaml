# yaml-language-server: $schema=../schemas/spec.schema.json
#
# Example procurement spec: a high-grade three-axis fibre-optic gyro for a 15-year GEO
# telecommunication mission. Figures are of the class of Airbus Astrix 120 / 200 units
# (ARW 0.0002 to 0.002 deg/sqrt(h), bias 0.002 to 0.01 deg/h, scale factor 20 to 100 ppm);
# the limits leave margin over those figures, as a customer would.
#
# Issue 2.0, the earlier issue of fog-geo-3axis.yaml (issue 2.1), kept to show
# `ecssgyro diff specs/fog-geo-3axis-2.0.yaml specs/fog-geo-3axis.yaml`. Issue 2.1 tightened the
# compensated bias (0.015 -> 0.01 deg/h), the ARW (0.004 -> 0.003 deg/sqrt(h)) and the output
# bandwidth (at least 8 Hz -> at least 10 Hz), restated the compensated scale factor accuracy in
# ppm (0.01 % here, the same limit), made the stimulation clause 5.4.13.1a applicable (tailored
# out here, pending the EGSE definition) and added GYR-STIM-020, and the bandwidths of the raw
# and cumulated increment outputs (GYR-BW-020, GYR-BW-030) that `ecssgyro check` finds missing
# here (4.9.1d: a bandwidth for each output).
ecssgyro: 1

document:
  id: GEO-AOCS-GYR-SPEC-0001
  issue: "2.0"
  title: Three-axis FOG unit for a GEO telecommunication platform
  customer: Example Satellite Prime
  mission: GEO telecommunication, 15 years in orbit after a 6-month transfer
  date: "2026-09-15"

defaults:
  performance_type: max
  confidence_level: 99.7 %
  statistical_interpretation: ensemble
  conditions: eol-operational
  verification: [test]

ensemble:
  description: >-
    All flight units of the lot (qualification model plus three flight models), each observed
    over the full operating temperature range and over the life, at the EOL conditions below.
  sensors: 4
  eol:
    lifetime: 15.5 year
    effects: [ageing, radiation, thermal cycling]
    description: Measured values plus the ageing and radiation allowances of analysis AN-GYR-012.

configuration:
  type: multiple-axis
  axes: 3
  axis_names: [X, Y, Z]
  reference_frame: MRF
  transformation_matrix:
    - [1.0, 0.0, 0.0]
    - [0.0, 1.0, 0.0]
    - [0.0, 0.0, 1.0]

modes:
  transitions:
    - {from: "off", to: start-up, trigger: power on}
    - {from: start-up, to: warm-up, trigger: autonomous, transient: validity flag raised when data are valid}
    - {from: warm-up, to: measurement, trigger: autonomous, transient: full performance reached}
    - {from: measurement, to: test, trigger: telecommand, transient: outputs flagged invalid}
    - {from: test, to: measurement, trigger: telecommand}
    - {from: measurement, to: programmable, trigger: telecommand with two-step enable}
    - {from: any, to: "off", trigger: power off at any time}
  reset: Software reset by telecommand and by power cycle, agreed in the ICD.
  test_mode_in_flight: Allowed for in-orbit diagnosis only, on ground request.
  misuse_protection: Two-step arm-and-fire telecommand for the test and programmable modes.

timing:
  measurement_frequency: 50 Hz
  housekeeping_frequency: 1 Hz
  operation: [synchronous, continuous]
  synchronisation_options: [data-interface, pulse]
  time_tag:
    kind: time-stamp
    counter_bits: 32
    resolution: 1 us
    clock: internal

outputs:
  - {name: increment-raw, kind: increment, processing: raw, register_bits: 32}
  - {name: increment-filtered, kind: increment, processing: filtered, register_bits: 32}
  - {name: cumulated, kind: cumulated-increment, processing: raw, register_bits: 32}

anti_aliasing:
  filter_frequency: 12 Hz
  can_be_disabled: true

stimulation:
  acquisition_frequency: 50 Hz
  egse: true

lifetime:
  ground:
    duration: 5 year
    operating_time: 3000 h
  in_orbit:
    duration: 15.5 year
    operating_time: 136000 h
  on_off_cycles:
    ground: 2000
    in_orbit: 200
  storage:
    temperature_range: [-30 degC, 50 degC]
    humidity: 60 %
    handling: Transport container with shock recorder; 15 g0 half-sine 11 ms at most.

interface:
  data_bus: RS-422 asynchronous link, 115.2 kbit/s, with a dedicated synchronisation pulse line
  test_connector: Dedicated 15-pin stimulation connector, capped for flight
  housekeeping_on_request: true

conditions:
  eol-operational:
    life: EOL
    description: Operational EOL envelope on the platform
    temperature_range: [-20 degC, 60 degC]
    temperature_slope: 1 degC/min
    radiation: 100 krad(Si) total ionising dose behind 2 mm Al; GEO proton and electron flux per the mission environment spec
    input_range: 10 deg/s
    measurement_ranges: [10 deg/s]
    max_linear_acceleration: 0.5 g0
    deadband_limit: 0.01 deg/h
    launch_loads: Qualification random vibration 20 gRMS per axis, 2 min; shock 1500 g0 SRS
    gravity_transition: Scale factor and bias shift from 1 g to 0 g included in the EOL allowance
    see: No functional interrupt for LET below 60 MeV cm2/mg; recovery within 1 s otherwise
    warm_up_effect: Performance figures apply after warm-up; warm-up values are given separately
    power_line_variation: 22 V to 37 V primary bus, ripple 500 mV peak-to-peak
    ageing: 15.5-year drift of bias and scale factor per analysis AN-GYR-012
    other_environment: Platform micro-vibration per ICD-MV-3; no shock in operation; 0.1 mT field

psd_sidedness: single-sided

requirements:
  # --- bias (5.4.2) ---------------------------------------------------------------------
  - id: GYR-BIAS-010
    metric: bias.compensated
    limit: 0.015 deg/h
    observation_time: 1000 s
    rationale: Attitude drift budget of the station-keeping mode
  - id: GYR-BIAS-020
    metric: bias.uncompensated
    limit: 1 deg/h
    observation_time: 1000 s
  - id: GYR-BIAS-030
    metric: bias.repeatability.switch-on
    limit: 0.005 deg/h
    off_duration: 1 h
    on_duration: 1 h
  - id: GYR-BIAS-040
    metric: bias.repeatability.mechanical
    limit: 0.01 deg/h
    environment: qualification random vibration and shock
    on_off_during_environment: "off"
  - id: GYR-BIAS-050
    metric: bias.repeatability.thermal-vacuum
    limit: 0.01 deg/h
    environment: 8 thermal vacuum cycles, -30 degC to +70 degC
    on_off_during_environment: "on"
  - id: GYR-BIAS-060
    metric: bias.repeatability.irradiation
    limit: 0.01 deg/h
    environment: Co-60 total dose test to 100 krad(Si)
    verification: [test, analysis]
  - id: GYR-BIAS-070
    metric: bias.max-over-life
    limit: 0.05 deg/h
    verification: [analysis]
  - id: GYR-BIAS-080
    metric: bias.stability
    limit: 0.005 deg/h
    performance_type: peak-to-peak
    period: 24 h
    observation_time: 1000 s
  - id: GYR-BIAS-090
    metric: bias.thermal-sensitivity
    limit: 0.005 deg/h
    temperature_range: [-20 degC, 60 degC]
  - id: GYR-BIAS-100
    metric: bias.thermal-gradient-sensitivity
    limit: 0.01 deg/h/(degC/min)
    temperature_range: [-20 degC, 60 degC]
    temperature_slope: 1 degC/min
  - id: GYR-BIAS-110
    metric: bias.magnetic-sensitivity
    limit: 0.01 deg/h/mT
    magnetic_range: 0.1 mT
  - id: GYR-BIAS-120
    metric: bias.specific-force-sensitivity
    limit: 0.005 deg/h/g0
    acceleration_range: 1 g0   # GEO in orbit: thrusters give under 1 g0; off at launch
    verification: [test, analysis]
  - id: GYR-BIAS-130
    metric: bias.microvibration-sensitivity
    limit: 0.005 deg/h
    environment: Reaction-wheel micro-vibration spectrum of ICD-MV-3
    verification: [test, analysis]

  # --- noise (5.4.3) --------------------------------------------------------------------
  - id: GYR-NOISE-010
    metric: noise.adev-template
    statistical_interpretation: temporal
    points:
      - {tau: 1 s, adev: 0.2 deg/h}
      - {tau: 10 s, adev: 0.07 deg/h}
      - {tau: 100 s, adev: 0.025 deg/h}
      - {tau: 1000 s, adev: 0.01 deg/h}
      - {tau: 10000 s, adev: 0.01 deg/h}
    test_duration: 100000 s
    estimate_accuracy: 25 %
  - id: GYR-NOISE-020
    metric: noise.psd-template
    statistical_interpretation: temporal
    points:
      - {frequency: 0.01 Hz, psd: 0.04 (deg/h)**2/Hz}
      - {frequency: 10 Hz, psd: 0.04 (deg/h)**2/Hz}
  - id: GYR-NOISE-030
    metric: noise.awn
    limit: 0.2 arcsec
    sampling_frequency: 50 Hz
    statistical_interpretation: temporal
  - id: GYR-NOISE-040
    metric: noise.quantisation
    limit: 0.1 arcsec
    statistical_interpretation: temporal
  - id: GYR-NOISE-050
    metric: noise.arw
    limit: 0.004 deg/sqrt(h)
    statistical_interpretation: temporal
  - id: GYR-NOISE-060
    metric: noise.bias-instability
    limit: 0.004 deg/h
    statistical_interpretation: temporal
  - id: GYR-NOISE-070
    metric: noise.rrw
    limit: 0.0005 deg/h/sqrt(h)
    statistical_interpretation: temporal
  - id: GYR-NOISE-080
    metric: noise.rate-ramp
    limit: 0.0002 deg/h/h
    statistical_interpretation: temporal
  - id: GYR-NOISE-090
    metric: noise.integrated
    limit: 1 arcsec
    period: 100 s
    statistical_interpretation: temporal

  # --- scale factor (5.4.4) -------------------------------------------------------------
  - id: GYR-SF-010
    metric: scale-factor.compensated
    nominal: 1
    limit: 0.01 %
  - id: GYR-SF-020
    metric: scale-factor.uncompensated
    nominal: 0.05 arcsec/LSB
    limit: 3000 ppm
  - id: GYR-SF-030
    metric: scale-factor.deadband
    limit: 0.01 deg/h
    max_error: 10 %
  - id: GYR-SF-040
    metric: scale-factor.non-linearity
    limit: 50 ppm
    input_range: [-10 deg/s, 10 deg/s]
  - id: GYR-SF-050
    metric: scale-factor.low-rate-non-linearity
    limit: 200 ppm
    input_range: [-0.1 deg/s, 0.1 deg/s]
  - id: GYR-SF-060
    metric: scale-factor.repeatability.switch-on
    limit: 20 ppm
    off_duration: 1 h
    on_duration: 1 h
  - id: GYR-SF-070
    metric: scale-factor.repeatability.mechanical
    limit: 30 ppm
    environment: qualification random vibration and shock
  - id: GYR-SF-080
    metric: scale-factor.repeatability.thermal-vacuum
    limit: 30 ppm
    environment: 8 thermal vacuum cycles, -30 degC to +70 degC
  - id: GYR-SF-090
    metric: scale-factor.repeatability.irradiation
    limit: 50 ppm
    environment: Co-60 total dose test to 100 krad(Si)
    verification: [test, analysis]
  - id: GYR-SF-100
    metric: scale-factor.stability
    limit: 30 ppm
    period: 30 day
  - id: GYR-SF-110
    metric: scale-factor.thermal-sensitivity
    limit: 50 ppm
    temperature_range: [-20 degC, 60 degC]

  # --- misalignment (5.4.5), half-cone ----------------------------------------------------
  - id: GYR-MIS-010
    metric: misalignment.absolute
    limit: 1 mrad
  - id: GYR-MIS-020
    metric: misalignment.relative
    limit: 0.5 mrad
  - id: GYR-MIS-030
    metric: misalignment.knowledge.absolute
    limit: 20 arcsec
    verification: [test, analysis]
  - id: GYR-MIS-040
    metric: misalignment.knowledge.delivery
    limit: 10 arcsec
  - id: GYR-MIS-050
    metric: misalignment.repeatability.absolute.mechanical
    limit: 5 arcsec
  - id: GYR-MIS-060
    metric: misalignment.repeatability.absolute.thermal-vacuum
    limit: 5 arcsec
  - id: GYR-MIS-070
    metric: misalignment.repeatability.relative.mechanical
    limit: 5 arcsec
  - id: GYR-MIS-080
    metric: misalignment.repeatability.relative.thermal-vacuum
    limit: 5 arcsec
  - id: GYR-MIS-090
    metric: misalignment.stability.absolute
    limit: 5 arcsec
    period: 1 year
    verification: [analysis]
  - id: GYR-MIS-100
    metric: misalignment.stability.relative
    limit: 5 arcsec
    period: 1 year
    verification: [analysis]
  - id: GYR-MIS-110
    metric: misalignment.thermal-sensitivity.absolute
    limit: 5 arcsec
    temperature_range: [-20 degC, 60 degC]
  - id: GYR-MIS-120
    metric: misalignment.thermal-sensitivity.relative
    limit: 3 arcsec
    temperature_range: [-20 degC, 60 degC]

  # --- datation, synchronisation and latency (5.4.6) -------------------------------------
  - id: GYR-TIME-010
    metric: datation.quantisation
    limit: 1 us
    verification: [analysis]
  - id: GYR-TIME-020
    metric: datation.scale-factor-error
    limit: 10 ppm
  - id: GYR-TIME-030
    metric: datation.jitter
    limit: 10 us
    verification: [analysis]
  - id: GYR-TIME-040
    metric: synchronisation.delay
    limit: 100 us
    verification: [analysis]
  - id: GYR-TIME-050
    metric: latency.tm-request
    limit: 1 ms
    verification: [analysis]
  - id: GYR-TIME-060
    metric: latency.availability
    limit: 5 ms
    verification: [analysis]

  # --- start-up and warm-up (4.3, 4.4, 5.4.7, 5.4.8) ----------------------------------------
  - id: GYR-START-010
    metric: start-up.duration
    limit: 5 s
  - id: GYR-START-020
    metric: start-up.rate-error
    limit: 1 %
    absolute_error: 0.5 deg/h
  - id: GYR-WARM-010
    metric: warm-up.duration
    limit: 15 min
  - id: GYR-WARM-020
    metric: warm-up.integrated-drift
    limit: 10 arcsec
  - id: GYR-WARM-030
    metric: bias.compensated
    phase: warm-up
    limit: 0.05 deg/h
    observation_time: 100 s

  # --- bandwidth, anti-aliasing, quantisation (5.4.9 to 5.4.11) ---------------------------
  - id: GYR-BW-010
    metric: output.bandwidth
    limit: 8 Hz
    output: increment-filtered
  - id: GYR-AA-010
    metric: anti-aliasing.template
    filter_frequency: 12 Hz
    static_gain: 0 dB
    max_overshoot: 3 dB
    points:
      - {at: Fr/16, max_phase: 6 deg}
      - {at: Fr, min_gain: -3 dB}
      - {at: 6.25 Fr, max_gain: -14 dB}
  - id: GYR-Q-010
    metric: output.quantisation
    limit: 0.05 arcsec
    output: increment-filtered

  # --- failure detection and stimulation (5.4.12, 5.4.13) ---------------------------------
  - id: GYR-FDIR-010
    metric: failure-detection.coverage
    limit: 90 %
    verification: [analysis]
  - id: GYR-FDIR-020
    metric: failure-detection.degraded-envelope
    text: >-
      After a single failure that the health status reports as degrading, the ARW stays below
      0.01 deg/sqrt(h) and the bias below 0.1 deg/h on the remaining channels.
    verification: [analysis]
  - id: GYR-FDIR-030
    metric: failure-detection.false-alarm
    limit: 0.1 %
    verification: [analysis]
  - id: GYR-STIM-010
    metric: stimulation.resolution
    limit: 0.1 deg/h

tailoring:
  - clause: 5.4.13.1a
    status: not-applicable
    rationale: The stimulation EGSE is defined at the preliminary design review; its figures enter the next issue.

# --- the unit as its data sheet presents it (Annex B) ---------------------------------------
product:
  name: Astrix 120-class three-axis FOG (example)
  supplier: Example Gyro Supplier
  configuration: Multiple-axis, three fibre-optic coils sharing one light source and one electronics
  interface: RS-422 asynchronous link, 115.2 kbit/s, plus a synchronisation pulse input
  power: 10 W
  voltage: 28 V
  voltage_range: [22 V, 37 V]
  output_frequency: 50 Hz
  operating_temperature: [-20 degC, 60 degC]
  mass: 4.9 kg
  dimensions: {width: 250 mm, depth: 180 mm, height: 130 mm}
  lifetime: 18 year
  flight_experience: Units of this class fly on GEO telecommunication and science platforms
  environments_tested:
    - Thermal vacuum cycling, -30 degC to +70 degC, 8 cycles
    - Random vibration 20 gRMS per axis, 2 min
    - Shock 1500 g0 SRS
    - Total ionising dose 100 krad(Si)
  failure_detection: Built-in test of light source power and loop closure; a health word per axis
  synchronisation: Synchronous on the external pulse or on a bus command, else free-running
  stimulation: Electrical stimulation of each channel through the test connector
  axes_dependency: The three axes share the light source, so its failure takes out all three
