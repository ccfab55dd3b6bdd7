# A spec that breaks every rule of `ecssgyro check` once. Each "expect:" comment names the
# finding codes the checker reports on that line; tests/cli/test_check.py holds it to that.
ecssgyro: 1
document:
  id: BROKEN-0001
  title: TBS  # expect: TBS
defaults:
  statistical_interpretation: ensemble
timing:
  measurement_frequency: 50 Hz
outputs:
  - {name: increment, kind: increment, register_bits: 8}
anti_aliasing:
  filter_frequency: 12 Hz
conditions:
  eol:
    input_range: 100 deg/s
psd_sidedness: TBS  # expect: COMPLETENESS
requirements:
  - id: BR-010
    metric: bias.compensated
    limit: 0.01 deg/h
    performance_type: max
    observation_time: 5000 s  # expect: CONS-BIAS-T-TAU
    conditions: eol
    verification: [test]
  - id: BR-010  # expect: REQ-DUPLICATE-ID
    metric: bias.uncompensated
    clause: 5.4.5.2.1a  # expect: REQ-CLAUSE-METRIC
    limit: 1 deg/h
    performance_type: max
    observation_time: 100 s
    conditions: nowhere  # expect: REQ-UNKNOWN-CONDITIONS
    verification: [test]
  - id: BR-030  # expect: REQ-NO-METHOD
    metric: noise.arw
    clause: 5.4.99a  # expect: REQ-UNKNOWN-CLAUSE
    limit: 0.005 deg/sqrt(h)
  - id: BR-040  # expect: REQ-NO-TOLERANCE, REQ-NO-PERFORMANCE-TYPE
    metric: bias.max-over-life
    verification: [analysis]
  - id: BR-050  # expect: CONS-CONFIDENCE-TYPE
    metric: noise.bias-instability
    limit: 0.01 deg/h
    performance_type: 95%
    confidence_level: 99.7 %
    verification: [test]
  - id: BR-060
    metric: statement
    clause: 4.2.1g
    text: The unit shall switch modes with an adequate transient.  # expect: WORDING-BANNED-TERM
    verification: [review-of-design]
  - id: BR-070
    metric: anti-aliasing.template
    filter_frequency: 30 Hz  # expect: CONS-AA-FREQUENCY, CONS-AA-NYQUIST
    points:
      - {at: Fr, min_gain: -3 dB}
    verification: [test]
  - id: BR-080
    metric: output.bandwidth
    limit: 20 Hz  # expect: CONS-AA-BANDWIDTH
    output: increment
    verification: [test]
  - id: BR-090
    metric: output.bandwidth
    limit: 5 Hz
    output: rate-output  # expect: REQ-UNKNOWN-OUTPUT
    verification: [test]
  - id: BR-100
    metric: noise.adev-template
    points:
      - {tau: 1 s, adev: 0.2 deg/h}
      - {tau: 1000 s, adev: 0.01 deg/h}
    test_duration: 3000 s  # expect: CONS-ALLAN-DURATION
    verification: [test]
  - id: BR-110
    metric: noise.quantisation
    limit: 0.01 arcsec
    verification: [test]
  - id: BR-120
    metric: output.quantisation
    limit: 1 arcsec  # expect: CONS-QUANTISATION-NOISE, CONS-REGISTER-SIZE
    output: increment
    verification: [test]
  - id: BR-130
    metric: start-up.duration
    limit: 60 s  # expect: CONS-STARTUP-WARMUP
    verification: [test]
  - id: BR-140
    metric: warm-up.duration
    limit: 10 s
    verification: [test]
  - id: BR-150
    metric: warm-up.duration
    limit: -10 s  # expect: VALUE-IMPOSSIBLE
    verification: [test]
tailoring:
  - {clause: 9.9.9z, status: not-applicable, rationale: no such clause}  # expect: TAILORING-UNKNOWN-CLAUSE
  - {clause: 5.4.13.1a, status: not-applicable, rationale: no stimulation}
  - {clause: 5.4.13.1a, status: not-applicable, rationale: twice}  # expect: TAILORING-DUPLICATE
