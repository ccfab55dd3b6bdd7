# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: bias sensitivity to magnetic flux density (5.4.2.2.6a). The unit sits in
# a three-axis Helmholtz coil that cancels the Earth's field, Z up, X east; the coil applies
# +-1 mT along the unit's X, Y and Z in turn, 900 s each, with zero-field windows between the
# pairs. 1 mT is ten times the spec's 0.1 mT range: a linear sensitivity is read with ten
# times the signal over the same noise.
name: magnetic-helmholtz
role: magnetic
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 900 s, magnetic_field: [0 mT, 0 mT, 0 mT]}
  - {kind: static, duration: 900 s, magnetic_field: [1 mT, 0 mT, 0 mT]}
  - {kind: static, duration: 900 s, magnetic_field: [-1 mT, 0 mT, 0 mT]}
  - {kind: static, duration: 900 s, magnetic_field: [0 mT, 0 mT, 0 mT]}
  - {kind: static, duration: 900 s, magnetic_field: [0 mT, 1 mT, 0 mT]}
  - {kind: static, duration: 900 s, magnetic_field: [0 mT, -1 mT, 0 mT]}
  - {kind: static, duration: 900 s, magnetic_field: [0 mT, 0 mT, 0 mT]}
  - {kind: static, duration: 900 s, magnetic_field: [0 mT, 0 mT, 1 mT]}
  - {kind: static, duration: 900 s, magnetic_field: [0 mT, 0 mT, -1 mT]}
  - {kind: static, duration: 900 s, magnetic_field: [0 mT, 0 mT, 0 mT]}
