# yaml-language-server: $schema=../../schemas/fmm-profile.schema.json
# Motion table about the local vertical, Z up: rate steps over whole revolutions, both signs.
name: sf-steps
role: motion-table
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 60 s}
  - kind: steps
    rates: [1 deg/s, -1 deg/s, 5 deg/s, -5 deg/s, 10 deg/s, -10 deg/s]
    revolutions: 2
    rest: 10 s
