# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: motion table about the local vertical, X axis up (X up, Z east):
# rate steps of both signs over whole revolutions. Along the table, X gives the scale
# factor and its non-linearity; across it, the two other axes give one of the two
# orientations each that the misalignment needs (5.4.5.3 note 1). The low rate, 0.09 deg/s
# (one revolution in 67 min), stays inside the spec's +-0.1 deg/s band with the Earth rate.
name: sf-table-x
role: motion-table
site: {name: Toulouse, latitude: 43.56 deg}
orientation: {x: up, z: east}
elapsed: 4 h
segments:
  - {kind: static, duration: 60 s}
  - {kind: steps, rates: [0.09 deg/s, -0.09 deg/s], revolutions: 1.02, rest: 10 s}
  - kind: steps
    rates: [1 deg/s, -1 deg/s, 5 deg/s, -5 deg/s, 10 deg/s, -10 deg/s]
    revolutions: 1.02
    rest: 10 s
