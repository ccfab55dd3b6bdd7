# A spec whose confidence levels no verdict can reach with its agreed ensemble
# (docs/statistics.md). Each "expect:" comment names the finding codes the checker reports on
# that line; tests/cli/test_check.py holds it to that.
ecssgyro: 1
document:
  id: BROKEN-STATS-0001
defaults:
  statistical_interpretation: ensemble
  confidence_level: 40 %  # expect: CONS-CONFIDENCE-LOW
  verification: [test]
ensemble:
  description: three qualification models, each over its whole campaign
  sensors: 3
requirements:
  # 3 sensors cannot bound a 99.7 % value at 99.7 %: the normal bound is |mean| + 55 s
  - id: BS-010  # expect: CONS-ENSEMBLE-SIZE
    metric: bias.compensated
    limit: 0.01 deg/h
    performance_type: 99.7%
    confidence_level: 99.7 %
    observation_time: 100 s
  # a distribution-free 95 % bound at 95 % needs 59 sensors; 3 leave a normal assumption
  - id: BS-020  # expect: CONS-DISTRIBUTION-FREE
    metric: scale-factor.compensated
    limit: 100 ppm
    nominal: 1
    performance_type: 95%
    confidence_level: 95 %
  # 3 sensors do bound a 68 % value at 68 % distribution-free: nothing to say
  - id: BS-030
    metric: misalignment.absolute
    limit: 1 mrad
    performance_type: 68%
    confidence_level: 68 %
  - id: BS-040
    metric: noise.arw
    limit: 0.005 deg/sqrt(h)
    confidence_level: 50 %  # expect: CONS-CONFIDENCE-LOW
