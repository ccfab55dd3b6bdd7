# yaml-language-server: $schema=../../schemas/eol-allowances.schema.json
# EOL allowances (5.1.2c) the supplier of the GEO FOG declares for `make demo`: what ageing
# and radiation add to each performance measured at BOL over the 15.5-year life of the spec.
# The FMM draws BOL units, so the simulated campaign carries these (`ecssgyro simulate
# --eol-allowances`). The figures are ASSUMED for the demo, of the order a FOG supplier's
# analysis gives (radiation-induced attenuation of the fibre raises the noise; ageing of the
# source and coil shifts bias and scale factor); a real campaign cites the real analysis.
# Every metric the spec verifies by test has an entry: an effect the analysis rules out is
# declared as zero, so that no EOL requirement rests on a BOL value by silence.
eol_allowances:
  # bias value: source ageing and radiation shift it
  - {metric: bias.compensated, kind: ageing, value: 0.001 deg/h, analysis: "AN-GYR-012 section 4.1, assumed"}
  - {metric: bias.compensated, kind: radiation, value: 0.0005 deg/h, analysis: "AN-GYR-012 section 5.1, assumed"}
  # bias stability: radiation raises the noise the stability includes
  - {metric: bias.stability, kind: radiation, value: 0.0002 deg/h, analysis: "AN-GYR-012 section 5.2, assumed"}
  # bias repeatability and thermal behaviour: ageing moves the bias, not its changes
  - {metric: bias.repeatability.*, kind: ageing, value: 0 deg/h, analysis: "AN-GYR-012 section 4.2, assumed"}
  - {metric: bias.thermal-sensitivity, kind: ageing, value: 0 deg/h, analysis: "AN-GYR-012 section 4.3, assumed"}
  - {metric: bias.thermal-gradient-sensitivity, kind: ageing, value: 0 deg/h/(degC/min), analysis: "AN-GYR-012 section 4.3, assumed"}
  # environment sensitivities: the shield and the coil mounts keep their properties
  - {metric: bias.magnetic-sensitivity, kind: ageing, value: 0 deg/h/mT, analysis: "AN-GYR-012 section 4.7, assumed"}
  - {metric: bias.specific-force-sensitivity, kind: ageing, value: 0 deg/h/g0, analysis: "AN-GYR-012 section 4.7, assumed"}
  - {metric: bias.microvibration-sensitivity, kind: ageing, value: 0 deg/h, analysis: "AN-GYR-012 section 4.7, assumed"}
  # noise: radiation-induced attenuation raises the white noise and the flicker floor
  - {metric: noise.arw, kind: radiation, value: 0.0002 deg/sqrt(h), analysis: "AN-GYR-012 section 5.3, assumed"}
  - {metric: noise.bias-instability, kind: radiation, value: 0.0002 deg/h, analysis: "AN-GYR-012 section 5.3, assumed"}
  - {metric: noise.adev-template, kind: radiation, value: 10 %, analysis: "AN-GYR-012 section 5.3, assumed"}
  - {metric: noise.psd-template, kind: radiation, value: 10 %, analysis: "AN-GYR-012 section 5.3, assumed"}
  - {metric: noise.integrated, kind: radiation, value: 0.05 arcsec, analysis: "AN-GYR-012 section 5.3, assumed"}
  - {metric: noise.awn, kind: other, value: 0 arcsec, analysis: "AN-GYR-012 section 6, assumed: digital readout"}
  - {metric: noise.quantisation, kind: other, value: 0 arcsec, analysis: "AN-GYR-012 section 6, assumed: digital readout"}
  # scale factor: source wavelength ageing and radiation
  - {metric: scale-factor.compensated, kind: ageing, value: 20 ppm, analysis: "AN-GYR-012 section 4.4, assumed"}
  - {metric: scale-factor.compensated, kind: radiation, value: 10 ppm, analysis: "AN-GYR-012 section 5.4, assumed"}
  - {metric: scale-factor.non-linearity, kind: ageing, value: 2 ppm, analysis: "AN-GYR-012 section 4.4, assumed"}
  - {metric: scale-factor.low-rate-non-linearity, kind: ageing, value: 2 ppm, analysis: "AN-GYR-012 section 4.4, assumed"}
  - {metric: scale-factor.deadband, kind: ageing, value: 0 deg/h, analysis: "AN-GYR-012 section 4.4, assumed"}
  - {metric: scale-factor.repeatability.*, kind: ageing, value: 0 ppm, analysis: "AN-GYR-012 section 4.4, assumed"}
  - {metric: scale-factor.stability, kind: ageing, value: 0 ppm, analysis: "AN-GYR-012 section 4.4, assumed"}
  - {metric: scale-factor.thermal-sensitivity, kind: ageing, value: 0 ppm, analysis: "AN-GYR-012 section 4.4, assumed"}
  # alignment: settling of the coil mounts over life
  - {metric: misalignment.absolute, kind: ageing, value: 0.02 mrad, analysis: "AN-GYR-012 section 4.5, assumed"}
  - {metric: misalignment.relative, kind: ageing, value: 0.02 mrad, analysis: "AN-GYR-012 section 4.5, assumed"}
  - {metric: misalignment.repeatability.*, kind: ageing, value: 0 arcsec, analysis: "AN-GYR-012 section 4.5, assumed"}
  - {metric: misalignment.thermal-sensitivity.*, kind: ageing, value: 0 arcsec, analysis: "AN-GYR-012 section 4.5, assumed"}
  # alignment knowledge over the life (5.4.5.2.2a): what moves the axes after delivery
  - {metric: misalignment.knowledge.absolute, kind: ageing, value: 4 arcsec, analysis: "AN-GYR-012 section 4.5, assumed"}
  - {metric: misalignment.knowledge.absolute, kind: other, value: 3 arcsec, analysis: "AN-GYR-012 section 7, assumed: launch shift, micro-gravity, outgassing and moisture release"}
  # timing: oscillator ageing
  - {metric: datation.scale-factor-error, kind: ageing, value: 1 ppm, analysis: "AN-GYR-012 section 4.6, assumed"}
  # functions the analysis finds unaffected by ageing and dose
  - {metric: start-up.duration, kind: other, value: 0 s, analysis: "AN-GYR-012 section 6, assumed"}
  - {metric: start-up.rate-error, kind: other, value: 0 %, analysis: "AN-GYR-012 section 6, assumed"}
  - {metric: warm-up.duration, kind: other, value: 0 min, analysis: "AN-GYR-012 section 6, assumed"}
  - {metric: warm-up.integrated-drift, kind: other, value: 0 arcsec, analysis: "AN-GYR-012 section 6, assumed"}
  - {metric: output.bandwidth, kind: other, value: 0 Hz, analysis: "AN-GYR-012 section 6, assumed"}
  - {metric: anti-aliasing.template, kind: other, value: 0 %, analysis: "AN-GYR-012 section 6, assumed"}
  - {metric: output.quantisation, kind: other, value: 0 arcsec, analysis: "AN-GYR-012 section 6, assumed"}
  - {metric: stimulation.resolution, kind: other, value: 0 deg/h, analysis: "AN-GYR-012 section 6, assumed"}
  - {metric: stimulation.scale-factor-error, kind: other, value: 0 %, analysis: "AN-GYR-012 section 6, assumed"}
