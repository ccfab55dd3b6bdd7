# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: motion table after the Co-60 total dose test, X axis up
# (X up, Z east): scale factor of X, one misalignment orientation of the two others.
name: irradiation-after-table-x
role: motion-table
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: irradiation, phase: after}
orientation: {x: up, z: east}
elapsed: 552 h
segments:
  - {kind: static, duration: 30 s}
  - {kind: steps, rates: [5 deg/s, -5 deg/s, 10 deg/s, -10 deg/s], revolutions: 1.02, rest: 10 s}
