# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: 1 h static before the Co-60 total dose test, X east, Z up:
# the bias before the environment.
name: irradiation-before-static
role: environment
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: irradiation, phase: before}
segments:
  - {kind: static, duration: 3600 s}
