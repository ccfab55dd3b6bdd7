# A statement of compliance against specs/fog-geo-3axis.yaml with one of each finding, at the
# line its expect comment announces (tests/cli/test_soc.py).
document:
  id: SOC-BROKEN
  issue: "1"
  supplier: Broken Supplier
  spec: {id: GEO-AOCS-GYR-SPEC-0001, issue: "2.0"}  # expect: SOC-SPEC-ISSUE
  deviations: broken-register.yaml
requirements:  # expect: SOC-NOT-ANSWERED
  - {id: GYR-NOPE-999, compliance: C}  # expect: SOC-UNKNOWN-ID
  - {id: GYR-BIAS-010, compliance: NC}  # expect: SOC-NO-REQUEST
  - {id: GYR-BIAS-020, compliance: open}  # expect: SOC-OPEN
  - {id: GYR-BIAS-030, compliance: NC, requests: [RFW-404]}  # expect: SOC-UNKNOWN-REQUEST
  - {id: GYR-BIAS-040, compliance: NC, requests: [RFW-001]}  # expect: SOC-REQUEST-SCOPE
  - {id: GYR-BIAS-050, compliance: NC, requests: [RFW-002]}  # expect: SOC-REQUEST-REJECTED
  - {id: GYR-BIAS-060, compliance: NA}  # expect: SOC-NA-APPLICABLE
  - {id: GYR-BIAS-070, compliance: PC, requests: [RFD-001]}
clauses:  # expect: SOC-NOT-ANSWERED
  - {id: 4.99.1a, compliance: C}  # expect: SOC-UNKNOWN-ID
  - {id: 4.2.1a, compliance: C}
documents:
  - {id: AN-1, issue: "1", method: analysis, closes: [4.2.1a, NOPE-1]}  # expect: SOC-DOCUMENT-UNKNOWN-ID
