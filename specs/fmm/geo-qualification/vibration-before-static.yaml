# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: 1 h static before the random vibration and shock, X east, Z up:
# the bias before the environment.
name: vibration-before-static
role: environment
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: vibration, phase: before}
segments:
  - {kind: static, duration: 3600 s}
