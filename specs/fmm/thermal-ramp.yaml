# yaml-language-server: $schema=../../schemas/fmm-profile.schema.json
# Thermal plateau at 20 degC, ramp to 50 degC at 1 degC/min, plateau, ramp back down.
name: thermal-ramp
role: thermal-ramp
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 7200 s}
temperature: 20 degC
thermal:
  - {plateau: 20 degC, duration: 1200 s}
  - {ramp_to: 50 degC, rate: 1 delta_degC/min}
  - {plateau: 50 degC, duration: 1200 s}
  - {ramp_to: 20 degC, rate: 1 delta_degC/min}
