# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: the scale factor of Z measured again 30 days after sf-table-z (X east,
# Z up), one pair of steps at +-10 deg/s: with the dated motion-table records in between it
# gives the periodic estimates of the scale factor stability over 30 days (5.4.4.3l).
name: sf-repeat-30d-table-z
role: motion-table
site: {name: Toulouse, latitude: 43.56 deg}
orientation: {x: east, z: up}
elapsed: 30 day
segments:
  - {kind: static, duration: 30 s}
  - {kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 1.02, rest: 10 s}
