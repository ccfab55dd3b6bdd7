# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: bias under micro-vibration (5.4.2.2.6c). Z up, X east, on a shaker that
# reproduces the reaction-wheel spectrum the spec names (wheel harmonics along the unit's
# diagonal), switched on and off in windows of 1200 s: quiet, shaken, quiet, shaken, quiet.
name: microvibration-wheels
role: micro-vibration
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 1200 s}
  - &shaken
    kind: static
    duration: 1200 s
    microvibration:
      label: Reaction-wheel micro-vibration spectrum of ICD-MV-3
      direction: [1, 1, 1]
      lines:
        - {frequency: 33 Hz, amplitude: 0.004 g0}     # wheel speed, 2000 rpm
        - {frequency: 66 Hz, amplitude: 0.006 g0}     # second harmonic
        - {frequency: 140 Hz, amplitude: 0.01 g0}     # structural mode
        - {frequency: 290 Hz, amplitude: 0.005 g0}
  - {kind: static, duration: 1200 s}
  - *shaken
  - {kind: static, duration: 1200 s}
