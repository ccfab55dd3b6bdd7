# yaml-language-server: $schema=../../schemas/fmm-profile.schema.json
# Static record before the vibration test.
name: static-before-vibration
role: environment
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: vibration, phase: before}
segments:
  - {kind: static, duration: 1800 s}
