# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: test mode with a staircase of constant stimulation windows (5.4.13),
# then injected failures, a reset and the programmable mode. Static, X east, Z up.
name: modes-stimulation-failures
role: failure
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 1200 s}
commands:
  - {at: 100 s, command: test}
  - {at: 850 s, command: measurement}
  - {at: 1130 s, command: reset}
  - {at: 1160 s, command: programmable}
  - {at: 1170 s, command: measurement}
stimulation:
  - {start: 110 s, duration: 120 s, amplitude: 0.05 deg/h}
  - {start: 230 s, duration: 120 s, amplitude: 0.1 deg/h}
  - {start: 350 s, duration: 120 s, amplitude: 0.2 deg/h}
  - {start: 470 s, duration: 120 s, amplitude: 1 deg/h}
  - {start: 590 s, duration: 120 s, amplitude: 10 deg/h}
  - {start: 710 s, duration: 120 s, amplitude: 100 deg/h}
failures:
  - {at: 900 s, failure: frozen, duration: 20 s}
  - {at: 950 s, failure: degraded, duration: 30 s, noise_factor: 20, bias_shift: 0.5 deg/h}
  - {at: 1020 s, failure: invalid, duration: 10 s}
  - {at: 1060 s, failure: frozen, duration: 10 s, detected: false, axis: X}
  - {at: 1100 s, failure: health, duration: 5 s, bits: [MEMORY]}
