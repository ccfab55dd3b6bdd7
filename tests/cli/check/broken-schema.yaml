# A spec the schema refuses; each "expect:" line carries a SCHEMA finding.
ecssgyro: 1
document:
  id: BROKEN-0002
  isue: "1"  # expect: SCHEMA
timing:
  measurement_frequency: 50 deg/h  # expect: SCHEMA
requirements:
  - id: BS-010
    metric: noise.arw
    limit: 0.005 deg/h  # expect: SCHEMA
  - id: BS-020
    metric: bias.compnsated  # expect: SCHEMA
