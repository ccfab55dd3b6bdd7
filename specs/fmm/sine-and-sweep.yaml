# yaml-language-server: $schema=../../schemas/fmm-profile.schema.json
# Bandwidth: sinusoids and a sweep of the table rate about Z up (5.4.9.2).
name: sine-sweep
role: sine
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: sine, amplitude: 1 deg/s, frequency: 0.5 Hz, duration: 20 s}
  - {kind: sine, amplitude: 1 deg/s, frequency: 2 Hz, duration: 20 s}
  - {kind: sweep, amplitude: 1 deg/s, f_start: 0.1 Hz, f_stop: 4 Hz, duration: 120 s}
