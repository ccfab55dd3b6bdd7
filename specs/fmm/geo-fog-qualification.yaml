# yaml-language-server: $schema=../../schemas/fmm-model.schema.json
# FMM of the unit the GEO spec (specs/fog-geo-3axis.yaml) procures: an Astrix-120-class
# three-axis fibre optic gyro with compensated increment output at the spec's 50 Hz and its
# 12 Hz anti-aliasing filter. Noise, bias and scale factor follow the data-sheet figures of
# DESIGN.md (ARW 0.002 deg/sqrt(h), here the worst unit of the lot, 0.0013 typical; bias
# 0.01 deg/h; scale factor 100 ppm); figures without a public source (thermal, timing,
# start-up, repeatabilities, RRW) are plausible assumptions, marked "assumed". The values
# are the supplier's, not the spec's limits: where the spec is tighter than this class of
# unit (bias stability, first-sample rate error) the demo shows it.
name: Astrix-120-class FOG, GEO qualification model
description: >
  Three orthogonal fibre optic gyro axes sharing one light source; compensated increment
  output at 50 Hz, raw and through a 2nd-order Butterworth anti-aliasing filter for a
  12 Hz template. Noise from the data-sheet figures; thermal, timing and start-up terms
  assumed.
technology: FOG
serial_prefix: QM120
reference_frame: MRF
axes:
  - {name: X, direction: [1, 0, 0]}
  - {name: Y, direction: [0, 1, 0]}
  - {name: Z, direction: [0, 0, 1]}
input_range: 20 deg/s
output:
  type: increment
  sample_rate: 50 Hz
  oversampling: 2          # internal grid 100 Hz: enough for the 20 Hz sines; 4 doubles the cost
  angle_lsb: 0.01 arcsec    # a 0.05 arcsec LSB would alone fill 70 % of the PSD template at 10 Hz
  rate_unit: deg/h
  angle_unit: arcsec
anti_aliasing:
  enabled: true
  filter_frequency: 12 Hz
  order: 2
  cutoff_ratio: 1.02
timing:
  time_tag_quantisation: 1 us                                              # assumed
  time_tag_scale_factor_error: {nominal: 0 ppm, spread: 2 ppm, worst_case: 6 ppm}  # assumed
  time_tag_jitter: 2 us                                                    # assumed
  delay: 1 ms                                                              # assumed
alignment:
  misalignment_x: {nominal: 0 arcsec, spread: 60 arcsec, worst_case: 180 arcsec}
  misalignment_y: {nominal: 0 arcsec, spread: 60 arcsec, worst_case: 180 arcsec}
  compensated_misalignment_x: {nominal: 0 arcsec, spread: 4 arcsec, worst_case: 12 arcsec}
  compensated_misalignment_y: {nominal: 0 arcsec, spread: 4 arcsec, worst_case: 12 arcsec}
  environment_repeatability: 1 arcsec                                      # assumed
  # assumed: a thermal tilt of the sensing axes of about 0.8 arcsec (1 sigma) per projection
  # over the spec's 80 K range
  temperature_sensitivity_x: {nominal: 0 arcsec/delta_degC, spread: 0.01 arcsec/delta_degC}
  temperature_sensitivity_y: {nominal: 0 arcsec/delta_degC, spread: 0.01 arcsec/delta_degC}
  # ageing of the alignment over the life is the supplier's declared allowance
  # (geo-fog-eol-allowances.yaml), not drawn here: a month of dated measurements cannot show it
scale_factor:
  error: {nominal: 0 ppm, spread: 300 ppm, worst_case: 1000 ppm}
  compensated_error: {nominal: 0 ppm, spread: 25 ppm, worst_case: 75 ppm}
  non_linearity: {nominal: 10 ppm, spread: 3 ppm}
  temperature_sensitivity: {nominal: 5 ppm/degC, spread: 2 ppm/degC}       # assumed
  compensated_temperature_sensitivity: {nominal: 0 ppm/degC, spread: 0.1 ppm/degC}
  switch_on_repeatability: 3 ppm                                           # assumed
  environment_repeatability: 5 ppm                                         # assumed
bias:
  value: {nominal: 0 deg/h, spread: 0.1 deg/h, worst_case: 0.3 deg/h}
  compensated_value: {nominal: 0 deg/h, spread: 0.002 deg/h, worst_case: 0.006 deg/h}
  temperature_sensitivity: {nominal: 0 deg/h/degC, spread: 0.005 deg/h/degC}   # assumed
  compensated_temperature_sensitivity: {nominal: 0 deg/h/degC, spread: 0.00001 deg/h/degC}
  temperature_gradient_sensitivity: {nominal: 0 deg/h/(degC/min), spread: 0.002 deg/h/(degC/min)}
  switch_on_repeatability: 0.001 deg/h                                     # assumed
  environment_repeatability: 0.0015 deg/h                                  # assumed
environment:
  # assumed: a mu-metal shielded coil (about 0.0002 deg/h per gauss and axis) and a slight
  # vibration rectification; a fibre coil has no first-order g-sensitivity, so the specific
  # force terms are left at zero (the positions test then reads the noise alone)
  magnetic_sensitivity:
    x: {nominal: 0 deg/h/mT, spread: 0.002 deg/h/mT}
    y: {nominal: 0 deg/h/mT, spread: 0.002 deg/h/mT}
    z: {nominal: 0 deg/h/mT, spread: 0.002 deg/h/mT}
  microvibration_rectification: {nominal: 0.5 deg/h/g0**2, spread: 0.2 deg/h/g0**2}
compensation:
  enabled: true
noise:
  arw: {nominal: 0.0013 deg/sqrt(h), spread: 0.0001 deg/sqrt(h), worst_case: 0.002 deg/sqrt(h)}
  awn: 0.005 arcsec
  bias_instability: {nominal: 0.0015 deg/h, worst_case: 0.003 deg/h}   # ADEV floor 0.001 deg/h
  rrw: 0.0001 deg/h/sqrt(h)                                                # assumed
temperature:
  reference: 25 degC                     # internal temperature in the lab: 20 degC + self-heating
  self_heating: 5 delta_degC
  measurement_bias: {nominal: 0 delta_degC, spread: 0.3 delta_degC}
  measurement_noise: 0.02 delta_degC
  quantisation: 0.01 delta_degC
  operating_min: -30 degC
  operating_max: 75 degC
start_up:
  start_up_duration: 3 s                                                   # assumed
  warm_up_duration: 600 s                                                  # assumed
  warm_up_bias_transient: {nominal: 0.02 deg/h, spread: 0.01 deg/h}        # assumed
  start_up_output: zero
