# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: bandwidth (5.4.9.2), Z up along the table: table-rate sines of
# 1 deg/s from 1 Hz to 20 Hz, 10 s each, bracketing the spec's 10 Hz bandwidth and the
# 12 Hz anti-aliasing filter frequency.
name: sine-bandwidth
role: sine
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 10 s}
  - {kind: sine, amplitude: 1 deg/s, frequency: 1 Hz, duration: 10 s}
  - {kind: sine, amplitude: 1 deg/s, frequency: 5 Hz, duration: 10 s}
  - {kind: sine, amplitude: 1 deg/s, frequency: 8 Hz, duration: 10 s}
  - {kind: sine, amplitude: 1 deg/s, frequency: 10 Hz, duration: 10 s}
  - {kind: sine, amplitude: 1 deg/s, frequency: 12 Hz, duration: 10 s}
  - {kind: sine, amplitude: 1 deg/s, frequency: 15 Hz, duration: 10 s}
  - {kind: sine, amplitude: 1 deg/s, frequency: 20 Hz, duration: 10 s}
