# yaml-language-server: $schema=../schemas/spec.schema.json
#
# Example procurement spec: a three-axis MEMS gyro unit for a 5-year LEO small satellite.
# Figures are of the class of the Safran Sensonor STIM300 (ARW 0.15 deg/sqrt(h), bias
# instability 0.5 deg/h, scale factor 500 ppm, non-linearity 25 to 50 ppm, misalignment
# 1 mrad). The unit is a commercial product without stimulation or optical cube, so the
# clauses about those are tailored out with their rationale.
ecssgyro: 1

document:
  id: LEO-SS-AOCS-GYR-0007
  issue: "1.0"
  title: MEMS rate sensor unit for a LEO small-satellite platform
  customer: Example Small Satellite Integrator
  mission: LEO sun-synchronous at 550 km, 5 years
  date: "2026-11-15"

defaults:
  performance_type: 1-sigma
  confidence_level: 68.27 %
  statistical_interpretation: mixed
  conditions: eol
  verification: [test]

ensemble:
  description: >-
    Three units of the flight lot, each measured at five temperature plateaus across the
    operating range; values at EOL add the radiation allowance of the lot test report.
  sensors: 3
  eol:
    lifetime: 5 year
    effects: [ageing, radiation]
    description: Measured value plus 20 % allowance for ageing and total dose (report RT-0042).

configuration:
  type: multiple-axis
  axes: 3
  axis_names: [X, Y, Z]
  reference_frame: MRF
  transformation_matrix: supplier

modes:
  transitions:
    - {from: "off", to: start-up, trigger: power on}
    - {from: start-up, to: measurement, trigger: autonomous, transient: first valid datagram after the start-up time}
    - {from: measurement, to: test, trigger: serial command}
    - {from: test, to: measurement, trigger: serial command or power cycle}
    - {from: any, to: "off", trigger: power off at any time}
  reset: Reset by power cycle only.
  test_mode_in_flight: Not used in flight.
  misuse_protection: The on-board software rejects test-mode commands outside ground sessions.

timing:
  measurement_frequency: 125 Hz
  housekeeping_frequency: 1 Hz
  operation: [synchronous, continuous]
  synchronisation_options: [data-interface, pulse]
  time_tag:
    kind: frame-counter
    counter_bits: 8
    clock: internal

outputs:
  - {name: rate, kind: rate, processing: compensated, register_bits: 24}
  - {name: increment, kind: increment, processing: compensated, register_bits: 24}

anti_aliasing:
  filter_frequency: 33 Hz
  can_be_disabled: false

lifetime:
  ground:
    duration: 2 year
    operating_time: 500 h
  in_orbit:
    duration: 5 year
    operating_time: 43800 h
  on_off_cycles:
    ground: 500
    in_orbit: 50
  storage:
    temperature_range: [-40 degC, 60 degC]
    humidity: 50 %
    handling: ESD-protected bag in a foam-lined case; no transport shock above 30 g0.

interface:
  data_bus: RS-422, 921.6 kbit/s datagrams at the measurement frequency
  housekeeping_on_request: true

conditions:
  eol:
    life: EOL
    description: Operational envelope on the platform at end of life
    temperature_range: [-10 degC, 50 degC]
    temperature_slope: 2 degC/min
    radiation: 20 krad(Si) total ionising dose behind the platform shielding
    input_range: 400 deg/s
    max_linear_acceleration: 2 g0
    deadband_limit: 0.5 deg/h
    launch_loads: Random vibration 14 gRMS per axis for 2 min in qualification
    gravity_transition: Bias shift from 1 g to 0 g within the g-sensitivity requirement
    see: Latch-up protected by the platform current limiter; recovery by power cycle
    warm_up_effect: No warm-up phase is specified; performance applies after start-up
    power_line_variation: 5 V regulated supply, 4.5 V to 5.5 V
    ageing: Included in the EOL allowance of report RT-0042
    other_environment: Reaction-wheel micro-vibration of the platform; 0.06 mT field

psd_sidedness: single-sided

requirements:
  # --- bias -------------------------------------------------------------------------------
  - id: MRS-B-01
    metric: bias.compensated
    limit: 10 deg/h
    observation_time: 100 s
  - id: MRS-B-02
    metric: bias.uncompensated
    limit: 250 deg/h
    observation_time: 100 s
    performance_type: max
  - id: MRS-B-03
    metric: bias.repeatability.switch-on
    limit: 4 deg/h
    off_duration: 10 min
    on_duration: 10 min
  - id: MRS-B-04
    metric: bias.repeatability.mechanical
    limit: 5 deg/h
    environment: Qualification random vibration
  - id: MRS-B-05
    metric: bias.repeatability.thermal-vacuum
    limit: 5 deg/h
    environment: 4 thermal vacuum cycles, -20 degC to +60 degC
  - id: MRS-B-06
    metric: bias.max-over-life
    limit: 20 deg/h
    performance_type: max
    verification: [analysis]
  - id: MRS-B-07
    metric: bias.stability
    limit: 1 deg/h
    period: 1 h
    observation_time: 100 s
  - id: MRS-B-08
    metric: bias.thermal-sensitivity
    limit: 10 deg/h
    performance_type: peak-to-peak
    temperature_range: [-10 degC, 50 degC]
  - id: MRS-B-09
    metric: bias.thermal-gradient-sensitivity
    limit: 2 deg/h/(degC/min)
    temperature_range: [-10 degC, 50 degC]
    temperature_slope: 2 degC/min
  - id: MRS-B-10
    metric: bias.magnetic-sensitivity
    limit: 1 deg/h/mT
    magnetic_range: 0.1 mT
    verification: [analysis]
  - id: MRS-B-11
    metric: bias.specific-force-sensitivity
    limit: 10 deg/h/g0
    acceleration_range: 2 g0
  - id: MRS-B-12
    metric: bias.microvibration-sensitivity
    limit: 1 deg/h
    environment: Reaction-wheel micro-vibration spectrum of the platform ICD
    verification: [analysis]

  # --- noise ------------------------------------------------------------------------------
  - id: MRS-N-01
    metric: noise.awn
    limit: 20 arcsec
    sampling_frequency: 125 Hz
    performance_type: max
    statistical_interpretation: temporal
  - id: MRS-N-02
    metric: noise.quantisation
    limit: 5 arcsec
    performance_type: max
    statistical_interpretation: temporal
  - id: MRS-N-03
    metric: noise.arw
    limit: 0.2 deg/sqrt(h)
    performance_type: max
    statistical_interpretation: temporal
  - id: MRS-N-04
    metric: noise.bias-instability
    limit: 0.8 deg/h
    performance_type: max
    statistical_interpretation: temporal
  - id: MRS-N-05
    metric: noise.rrw
    limit: 0.05 deg/h/sqrt(h)
    performance_type: max
    statistical_interpretation: temporal
  - id: MRS-N-06
    metric: noise.rate-ramp
    limit: 0.1 deg/h/h
    performance_type: max
    statistical_interpretation: temporal

  # --- scale factor -----------------------------------------------------------------------
  - id: MRS-SF-01
    metric: scale-factor.compensated
    nominal: 1
    limit: 500 ppm
  - id: MRS-SF-02
    metric: scale-factor.uncompensated
    nominal: 1
    limit: 5000 ppm
    performance_type: max
  - id: MRS-SF-03
    metric: scale-factor.deadband
    limit: 0.5 deg/h
    max_error: 20 %
    performance_type: max
  - id: MRS-SF-04
    metric: scale-factor.non-linearity
    limit: 50 ppm
    input_range: [-400 deg/s, 400 deg/s]
  - id: MRS-SF-05
    metric: scale-factor.low-rate-non-linearity
    limit: 500 ppm
    input_range: [-1 deg/s, 1 deg/s]
  - id: MRS-SF-06
    metric: scale-factor.repeatability.switch-on
    limit: 200 ppm
    off_duration: 10 min
    on_duration: 10 min
  - id: MRS-SF-07
    metric: scale-factor.repeatability.mechanical
    limit: 300 ppm
    environment: Qualification random vibration
  - id: MRS-SF-08
    metric: scale-factor.repeatability.thermal-vacuum
    limit: 300 ppm
    environment: 4 thermal vacuum cycles, -20 degC to +60 degC
  - id: MRS-SF-09
    metric: scale-factor.stability
    limit: 300 ppm
    period: 30 day
  - id: MRS-SF-10
    metric: scale-factor.thermal-sensitivity
    limit: 500 ppm
    performance_type: peak-to-peak
    temperature_range: [-10 degC, 50 degC]

  # --- misalignment -----------------------------------------------------------------------
  - id: MRS-M-01
    metric: misalignment.absolute
    limit: 1 mrad
  - id: MRS-M-02
    metric: misalignment.relative
    limit: 1 mrad
  - id: MRS-M-03
    metric: misalignment.knowledge.absolute
    limit: 0.5 mrad
  - id: MRS-M-04
    metric: misalignment.repeatability.absolute.mechanical
    limit: 0.2 mrad
  - id: MRS-M-05
    metric: misalignment.repeatability.absolute.thermal-vacuum
    limit: 0.2 mrad
  - id: MRS-M-06
    metric: misalignment.repeatability.relative.mechanical
    limit: 0.2 mrad
  - id: MRS-M-07
    metric: misalignment.repeatability.relative.thermal-vacuum
    limit: 0.2 mrad
  - id: MRS-M-08
    metric: misalignment.stability.absolute
    limit: 0.2 mrad
    period: 1 year
    verification: [analysis]
  - id: MRS-M-09
    metric: misalignment.stability.relative
    limit: 0.2 mrad
    period: 1 year
    verification: [analysis]
  - id: MRS-M-10
    metric: misalignment.thermal-sensitivity.absolute
    limit: 0.3 mrad
    temperature_range: [-10 degC, 50 degC]
  - id: MRS-M-11
    metric: misalignment.thermal-sensitivity.relative
    limit: 0.3 mrad
    temperature_range: [-10 degC, 50 degC]

  # --- timing -----------------------------------------------------------------------------
  - id: MRS-T-01
    metric: datation.quantisation
    limit: 10 us
    performance_type: max
    verification: [analysis]
  - id: MRS-T-02
    metric: datation.scale-factor-error
    limit: 50 ppm
    performance_type: max
  - id: MRS-T-03
    metric: datation.jitter
    limit: 50 us
    performance_type: max
    verification: [analysis]
  - id: MRS-T-04
    metric: synchronisation.delay
    limit: 1 ms
    performance_type: max
    verification: [analysis]
  - id: MRS-T-05
    metric: latency.tm-request
    limit: 2 ms
    performance_type: max
    verification: [analysis]
  - id: MRS-T-06
    metric: latency.availability
    limit: 4 ms
    performance_type: max
    verification: [analysis]

  # --- start-up and warm-up ---------------------------------------------------------------
  - id: MRS-S-01
    metric: start-up.duration
    limit: 1 s
    performance_type: max
  - id: MRS-S-02
    metric: start-up.rate-error
    limit: 1 %
    absolute_error: 20 deg/h
    performance_type: max
  - id: MRS-S-03
    metric: warm-up.duration
    limit: 1 s
    performance_type: max
  - id: MRS-S-04
    metric: warm-up.integrated-drift
    limit: 0.01 deg
    performance_type: max

  # --- bandwidth, anti-aliasing, quantisation ---------------------------------------------
  - id: MRS-F-01
    metric: output.bandwidth
    limit: 30 Hz
    output: rate
    performance_type: max
  - id: MRS-F-02
    metric: anti-aliasing.template
    filter_frequency: 33 Hz
    static_gain: 0 dB
    max_overshoot: 3 dB
    points:
      - {at: Fr/16, max_phase: 10 deg}
      - {at: Fr, min_gain: -3 dB}
      - {at: 6.25 Fr, max_gain: -14 dB}
  - id: MRS-F-03
    metric: output.quantisation
    limit: 0.2 deg/h
    output: rate
    performance_type: max

  # --- failure detection ------------------------------------------------------------------
  - id: MRS-H-01
    metric: failure-detection.coverage
    limit: 80 %
    performance_type: max
    verification: [analysis]
  - id: MRS-H-02
    metric: failure-detection.degraded-envelope
    text: >-
      After a single failure that the status word reports, each remaining axis keeps its ARW
      below 0.5 deg/sqrt(h) and its bias below 50 deg/h.
    verification: [analysis]
  - id: MRS-H-03
    metric: failure-detection.false-alarm
    limit: 0.5 %
    performance_type: max
    verification: [analysis]

tailoring:
  - clause: 4.12.1c
    status: not-applicable
    rationale: The commercial unit has no stimulation input; AOCS tests inject rates on the table.
  - clause: 5.4.13.1a
    status: not-applicable
    rationale: No stimulation function on this unit (see 4.12.1c).
  - clause: 5.4.2.2.3d
    status: not-applicable
    rationale: Radiation is covered by the lot total-dose test; its effect enters the EOL allowance.
  - clause: 5.4.4.2.3e
    status: not-applicable
    rationale: As for 5.4.2.2.3d, the irradiation effect enters the EOL allowance.
  - clause: 5.4.5.2.2b
    status: not-applicable
    rationale: The unit has no optical cube, so no alignment reference frame exists.
  - clause: 5.4.10.2a
    status: modified
    text: >-
      The anti-aliasing filter meets the template of MRS-F-02, whose phase point at Fr/16 is
      relaxed to 10 deg for the built-in filter of the unit.
    rationale: The commercial unit's filter cannot be changed; the AOCS loop tolerates 10 deg.

# --- the unit as its data sheet presents it (Annex B) ---------------------------------------
product:
  name: STIM300-class MEMS rate sensor unit (example)
  supplier: Example MEMS Supplier
  configuration: Multiple-axis, three MEMS gyros with independent sense electronics
  interface: RS-422, 921.6 kbit/s datagrams
  power: 1.5 W
  voltage: 5 V
  voltage_range: [4.5 V, 5.5 V]
  output_frequency: 125 Hz
  operating_temperature: [-40 degC, 85 degC]
  mass: 55 g
  dimensions: {width: 45 mm, depth: 39 mm, height: 22 mm}
  lifetime: 5 year
  flight_experience: Commercial unit flown on several LEO small satellites
  environments_tested:
    - Thermal cycling, -40 degC to +85 degC
    - Random vibration 14 gRMS per axis, 2 min
    - Total ionising dose 20 krad(Si) on a lot sample
  failure_detection: Status byte per datagram with per-axis range and self-test flags
  synchronisation: External trigger input or free-running at the output frequency
  stimulation: None; tested with applied rates only
  axes_dependency: Axes are independent but share the power supply and the serial link
