# yaml-language-server: $schema=../../schemas/fmm-profile.schema.json
# Static record after the vibration test: bias, SF and alignment shifted by their repeatability.
name: static-after-vibration
role: environment
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: vibration, phase: after}
segments:
  - {kind: static, duration: 1800 s}
