# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: dated alignment measurement against the reference cube, day 10, Y axis
# up (the other two across the table). The bench sights the unit's cube to know its mounting,
# to 2 arcsec (1 sigma) about each axis; the four dated measurements of the three mountings
# give the alignment knowledge at delivery (5.4.5.2.2b) and, with the declared allowances,
# over the life (5.4.5.2.2a).
name: align-cube-day10-table-y
role: alignment
site: {name: Toulouse, latitude: 43.56 deg}
orientation: {x: north, z: east}
elapsed: 10 day
reference_cube: {measurement_error: 2 arcsec}
segments:
  - {kind: static, duration: 30 s}
  - {kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 1.02, rest: 10 s}
