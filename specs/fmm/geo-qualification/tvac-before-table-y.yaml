# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: motion table before the thermal vacuum cycles, Y axis up
# (X west, Z north): scale factor of Y, one misalignment orientation of the two others.
name: tvac-before-table-y
role: motion-table
site: {name: Toulouse, latitude: 43.56 deg}
environment: {label: thermal vacuum, phase: before}
orientation: {x: west, z: north}
elapsed: 217 h
segments:
  - {kind: static, duration: 30 s}
  - {kind: steps, rates: [5 deg/s, -5 deg/s, 10 deg/s, -10 deg/s], revolutions: 1.02, rest: 10 s}
