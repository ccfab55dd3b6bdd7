# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: deadband staircase, table axis horizontal towards east with Z along it
# (X up, Z east), so that Z sees no Earth rate: constant table rates of 0, +-0.01 and
# +-0.02 deg/h, the limit of the spec's deadband and twice it (5.4.4.3i). Steps of 1800 s
# keep the demo short: each step mean carries about 0.0023 deg/h of noise, so a response
# ratio between neighbouring steps is known to about 0.33, and one that falls within two
# sigma of the 0.1 threshold leaves the verdict open (longer steps decide it).
name: deadband-staircase-z
role: motion-table
site: {name: Toulouse, latitude: 43.56 deg}
orientation: {x: up, z: east}
elapsed: 1 day
segments:
  - {kind: rate, rate: -0.02 deg/h, duration: 1800 s, table_axis: east}
  - {kind: rate, rate: -0.01 deg/h, duration: 1800 s, table_axis: east}
  - {kind: rate, rate: 0 deg/h, duration: 1800 s, table_axis: east}
  - {kind: rate, rate: 0.01 deg/h, duration: 1800 s, table_axis: east}
  - {kind: rate, rate: 0.02 deg/h, duration: 1800 s, table_axis: east}
