# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: bias sensitivity to specific force (5.4.2.2.6b). Six static positions on
# the table, 1200 s each, with each of the unit's axes up and then down: the specific force
# of gravity, 1 g0, along +-X, +-Y and +-Z. The difference between opposite positions gives
# the g-sensitivity free of the g-squared terms (they are the same in both).
name: specific-force-positions
role: specific-force
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 1200 s, orientation: {x: east, z: up}}       # +Z up
  - {kind: static, duration: 1200 s, orientation: {x: east, z: down}}     # -Z up
  - {kind: static, duration: 1200 s, orientation: {x: up, z: east}}       # +X up
  - {kind: static, duration: 1200 s, orientation: {x: down, z: east}}     # -X up
  - {kind: static, duration: 1200 s, orientation: {x: north, z: east}}    # +Y up
  - {kind: static, duration: 1200 s, orientation: {x: north, z: west}}    # -Y up
