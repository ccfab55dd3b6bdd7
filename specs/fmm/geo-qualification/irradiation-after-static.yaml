# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: 1 h static after the Co-60 total dose test, X east, Z up:
# the bias after the environment.
# The FMM applies its environment repeatabilities to 'after' records.
name: irradiation-after-static
role: environment
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: irradiation, phase: after}
segments:
  - {kind: static, duration: 3600 s}
