# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: motion table after the random vibration and shock, Z axis up
# (X east, Z up): scale factor of Z, one misalignment orientation of the two others.
name: vibration-after-table-z
role: motion-table
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: vibration, phase: after}
orientation: {x: east, z: up}
elapsed: 170 h
segments:
  - {kind: static, duration: 30 s}
  - {kind: steps, rates: [5 deg/s, -5 deg/s, 10 deg/s, -10 deg/s], revolutions: 1.02, rest: 10 s}
