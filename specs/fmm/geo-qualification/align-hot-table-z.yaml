# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: motion table on a 60 degC plateau, Z axis up (X east, Z up):
# across the table, the two other axes give one of the two orientations each that the
# misalignment needs; with the 20 degC mountings, the alignment at three temperature
# levels gives its thermal sensitivity over the spec's range (5.4.5.2.5, 5.4.5.3e).
name: align-hot-table-z
role: motion-table
site: {name: Toulouse, latitude: 43.56 deg}
orientation: {x: east, z: up}
temperature: 60 degC
elapsed: 76 h
segments:
  - {kind: static, duration: 30 s}
  - {kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 1.02, rest: 10 s}
