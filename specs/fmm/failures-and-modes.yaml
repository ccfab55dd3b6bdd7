# yaml-language-server: $schema=../../schemas/fmm-profile.schema.json
# Mode changes, stimulation in test mode, reset and injected failures.
name: failures-modes
role: failure
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 600 s}
commands:
  - {at: 100 s, command: test}
  - {at: 160 s, command: measurement}
  - {at: 300 s, command: reset}
  - {at: 400 s, command: programmable}
  - {at: 420 s, command: measurement}
stimulation:
  - {start: 110 s, duration: 40 s, kind: sine, amplitude: 10 deg/h, frequency: 0.1 Hz}
failures:
  - {at: 200 s, failure: frozen, duration: 20 s}
  - {at: 240 s, failure: degraded, duration: 30 s, noise_factor: 20, bias_shift: 0.5 deg/h}
  - {at: 450 s, failure: invalid, duration: 10 s}
  - {at: 500 s, failure: frozen, duration: 10 s, detected: false, axis: X}
  - {at: 550 s, failure: health, duration: 5 s, bits: [MEMORY]}
