# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: 1 h static after the thermal vacuum cycles, X east, Z up:
# the bias after the environment.
# The FMM applies its environment repeatabilities to 'after' records.
name: tvac-after-static
role: environment
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: thermal vacuum, phase: after}
segments:
  - {kind: static, duration: 3600 s}
