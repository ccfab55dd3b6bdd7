# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: motion table after the thermal vacuum cycles, Z axis up
# (X east, Z up): scale factor of Z, one misalignment orientation of the two others.
name: tvac-after-table-z
role: motion-table
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: thermal vacuum, phase: after}
orientation: {x: east, z: up}
elapsed: 386 h
segments:
  - {kind: static, duration: 30 s}
  - {kind: steps, rates: [5 deg/s, -5 deg/s, 10 deg/s, -10 deg/s], revolutions: 1.02, rest: 10 s}
