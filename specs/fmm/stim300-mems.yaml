# yaml-language-server: $schema=../../schemas/fmm-model.schema.json
# FMM of a STIM300-class MEMS gyro module (figures of DESIGN.md: ARW 0.15 deg/sqrt(h), bias
# instability 0.5 deg/h, scale factor 500 ppm, non-linearity 25-50 ppm, misalignment 1 mrad).
# Terms without a public source (thermal, timing, start-up) are assumed placeholders.
name: STIM300-class MEMS
description: >
  Three-axis MEMS gyro, rate output at 125 Hz with its internal low-pass filter; uncompensated
  thermal terms assumed.
technology: MEMS
serial_prefix: S300
axes:
  - {name: X, direction: [1, 0, 0]}
  - {name: Y, direction: [0, 1, 0]}
  - {name: Z, direction: [0, 0, 1]}
input_range: 400 deg/s
output:
  type: rate
  sample_rate: 125 Hz
  oversampling: 4
  angle_lsb: 0.0001 deg
  rate_unit: deg/h
anti_aliasing:
  filter_frequency: 31.25 Hz
timing:
  time_tag_quantisation: 10 us
  time_tag_jitter: 50 us
  delay: 1 ms
alignment:
  misalignment_x: {nominal: 0 mrad, spread: 0.5 mrad, worst_case: 1 mrad}
  misalignment_y: {nominal: 0 mrad, spread: 0.5 mrad, worst_case: 1 mrad}
scale_factor:
  error: {nominal: 0 ppm, spread: 170 ppm, worst_case: 500 ppm}
  non_linearity: {nominal: 25 ppm, spread: 8 ppm, worst_case: 50 ppm}
  temperature_sensitivity: {nominal: 0 ppm/degC, spread: 10 ppm/degC}
  switch_on_repeatability: 50 ppm
bias:
  value: {nominal: 0 deg/h, spread: 50 deg/h, worst_case: 250 deg/h}
  temperature_sensitivity: {nominal: 0 deg/h/degC, spread: 1 deg/h/degC}
  switch_on_repeatability: 4 deg/h
  environment_repeatability: 5 deg/h
noise:
  arw: {nominal: 0.15 deg/sqrt(h), worst_case: 0.2 deg/sqrt(h)}
  bias_instability: {nominal: 0.75 deg/h, worst_case: 1.0 deg/h}   # ADEV floor 0.5 deg/h
  rrw: 0.5 deg/h/sqrt(h)
temperature:
  self_heating: 3 delta_degC
  measurement_noise: 0.05 delta_degC
  quantisation: 0.01 delta_degC
start_up:
  start_up_duration: 0.5 s
  warm_up_duration: 60 s
  warm_up_bias_transient: 20 deg/h
