# yaml-language-server: $schema=../../schemas/fmm-profile.schema.json
# Six static positions, each reference axis up then down, for bias and misalignment.
name: six-position
role: multi-position
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 300 s, orientation: {x: east, z: up}}
  - {kind: static, duration: 300 s, orientation: {x: west, z: down}}
  - {kind: static, duration: 300 s, orientation: {x: up, z: west}}
  - {kind: static, duration: 300 s, orientation: {x: down, z: east}}
  - {kind: static, duration: 300 s, orientation: {x: north, z: east}}
  - {kind: static, duration: 300 s, orientation: {x: south, z: west}}
