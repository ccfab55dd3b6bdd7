# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: three switch-ons, each on for 1 h and followed by 1 h off (the spec's
# on and off durations), Z up along the table axis. After each switch-on 3300 s static
# (start-up, warm-up, stabilised bias), then rate steps over whole revolutions (scale
# factor of that switch-on; no rest between the steps, so that the table only stops where
# it started and every static sample sees the same Earth rate), then rest until the
# switch-off.
name: switch-on-cycles
role: switch-on
site: {name: Toulouse, latitude: 43.56 deg}
start: switch-on
segments:
  - {kind: static, duration: 3300 s}
  - {kind: steps, rates: [10 deg/s, -10 deg/s, 5 deg/s, -5 deg/s], revolutions: 1.02}
  - {kind: static, duration: 6979.68 s}   # rest, 1 h off, the next switch-on, 3300 s static
  - {kind: steps, rates: [10 deg/s, -10 deg/s, 5 deg/s, -5 deg/s], revolutions: 1.02}
  - {kind: static, duration: 6979.68 s}
  - {kind: steps, rates: [10 deg/s, -10 deg/s, 5 deg/s, -5 deg/s], revolutions: 1.02}
  - {kind: static, duration: 79.68 s}
commands:
  - {at: 3600 s, command: power_off}
  - {at: 7200 s, command: power_on}
  - {at: 10800 s, command: power_off}
  - {at: 14400 s, command: power_on}
