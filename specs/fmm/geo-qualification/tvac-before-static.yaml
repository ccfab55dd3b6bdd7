# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: 1 h static before the thermal vacuum cycles, X east, Z up:
# the bias before the environment.
name: tvac-before-static
role: environment
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: thermal vacuum, phase: before}
segments:
  - {kind: static, duration: 3600 s}
