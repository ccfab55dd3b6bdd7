# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: thermal test over the spec's operating range, Z up along the table.
# Plateaus of 4100 s at 20, -20 and 60 degC (3000 s static for the bias, then rate steps
# over whole revolutions for the scale factor), joined by ramps at 1 degC/min down, up
# and down again (bias thermal sensitivity, gradient sensitivity and scale factor thermal
# sensitivity from rising and falling ramps).
name: thermal-plateaus-ramps
role: thermal-plateau
site: {name: Toulouse, latitude: 43.56 deg}
temperature: 20 degC
thermal:
  - {plateau: 20 degC, duration: 4100 s}
  - {ramp_to: -20 degC, rate: 1 delta_degC/min}
  - {plateau: -20 degC, duration: 4100 s}
  - {ramp_to: 60 degC, rate: 1 delta_degC/min}
  - {plateau: 60 degC, duration: 4100 s}
  - {ramp_to: 20 degC, rate: 1 delta_degC/min}
segments:
  - {kind: static, duration: 3000 s}
  - &runs
    kind: steps
    rates: [1 deg/s, -1 deg/s, 5 deg/s, -5 deg/s, 10 deg/s, -10 deg/s]
    revolutions: 1.02      # no rest: the table stops only where it started
  - {kind: static, duration: 5545.28 s}      # plateau end, ramp to -20 degC, 3000 s static
  - *runs
  - {kind: static, duration: 7945.28 s}      # plateau end, ramp to 60 degC, 3000 s static
  - *runs
  - {kind: static, duration: 2545.28 s}      # plateau end, ramp back to 20 degC
