# yaml-language-server: $schema=../../schemas/fmm-model.schema.json
# FMM of an Astrix-120-class three-axis fibre optic gyro (figures of DESIGN.md: ARW
# 0.002 deg/sqrt(h), bias 0.01 deg/h, scale factor 100 ppm). Values without a public source
# (timing, temperature sensitivities, start-up) are plausible placeholders, marked "assumed".
name: Astrix-120-class FOG
description: >
  Three orthogonal fibre optic gyro axes, compensated output at 10 Hz. Noise from the
  data-sheet figures; thermal and timing terms assumed.
technology: FOG
serial_prefix: A120
reference_frame: MRF
axes:
  - {name: X, direction: [1, 0, 0]}
  - {name: Y, direction: [0, 1, 0]}
  - {name: Z, direction: [0, 0, 1]}
input_range: 20 deg/s
output:
  type: increment
  sample_rate: 10 Hz
  oversampling: 4
  angle_lsb: 0.01 arcsec
  rate_unit: deg/h
  angle_unit: arcsec
anti_aliasing:
  enabled: true
  filter_frequency: 2 Hz
  order: 2
  cutoff_ratio: 1.02
timing:
  time_tag_quantisation: 1 us              # assumed
  time_tag_scale_factor_error: {nominal: 0 ppm, spread: 5 ppm, worst_case: 20 ppm}
  time_tag_jitter: 10 us                   # assumed
  delay: 2 ms                              # assumed
alignment:
  misalignment_x: {nominal: 0 arcsec, spread: 60 arcsec, worst_case: 180 arcsec}
  misalignment_y: {nominal: 0 arcsec, spread: 60 arcsec, worst_case: 180 arcsec}
  compensated_misalignment_x: {nominal: 0 arcsec, spread: 5 arcsec, worst_case: 15 arcsec}
  compensated_misalignment_y: {nominal: 0 arcsec, spread: 5 arcsec, worst_case: 15 arcsec}
  environment_repeatability: 2 arcsec
scale_factor:
  error: {nominal: 0 ppm, spread: 300 ppm, worst_case: 1000 ppm}
  compensated_error: {nominal: 0 ppm, spread: 33 ppm, worst_case: 100 ppm}
  non_linearity: {nominal: 10 ppm, spread: 3 ppm}
  temperature_sensitivity: {nominal: 5 ppm/degC, spread: 2 ppm/degC}
  compensated_temperature_sensitivity: {nominal: 0 ppm/degC, spread: 0.3 ppm/degC}
  switch_on_repeatability: 5 ppm
  environment_repeatability: 10 ppm
bias:
  value: {nominal: 0 deg/h, spread: 0.1 deg/h, worst_case: 0.3 deg/h}
  compensated_value: {nominal: 0 deg/h, spread: 0.002 deg/h, worst_case: 0.006 deg/h}
  temperature_sensitivity: {nominal: 0 deg/h/degC, spread: 0.005 deg/h/degC}
  compensated_temperature_sensitivity: {nominal: 0 deg/h/degC, spread: 0.0002 deg/h/degC}
  temperature_gradient_sensitivity: {nominal: 0 deg/h/(degC/min), spread: 0.002 deg/h/(degC/min)}
  switch_on_repeatability: 0.002 deg/h
  environment_repeatability: 0.003 deg/h
compensation:
  enabled: true
noise:
  arw: {nominal: 0.002 deg/sqrt(h), worst_case: 0.003 deg/sqrt(h)}
  awn: 0.005 arcsec
  bias_instability: {nominal: 0.0015 deg/h, worst_case: 0.003 deg/h}   # ADEV floor 0.001 deg/h
  rrw: 0.0005 deg/h/sqrt(h)
temperature:
  reference: 25 degC                     # internal temperature in the lab: 20 degC + self-heating
  self_heating: 5 delta_degC
  measurement_bias: {nominal: 0 delta_degC, spread: 0.3 delta_degC}
  measurement_noise: 0.02 delta_degC
  quantisation: 0.01 delta_degC
  operating_min: -30 degC
  operating_max: 60 degC
start_up:
  start_up_duration: 5 s
  warm_up_duration: 600 s
  warm_up_bias_transient: {nominal: 0.05 deg/h, spread: 0.02 deg/h}
  start_up_output: zero
