# yaml-language-server: $schema=../../schemas/fmm-profile.schema.json
# Three switch-on cycles with off periods: start-up, warm-up, bias repeatability.
name: switch-on-cycles
role: switch-on
site: {name: Toulouse, latitude: 43.56 deg}
start: switch-on
segments:
  - {kind: static, duration: 5400 s}
commands:
  - {at: 1500 s, command: power_off}
  - {at: 1800 s, command: power_on}
  - {at: 3300 s, command: power_off}
  - {at: 3600 s, command: power_on}
