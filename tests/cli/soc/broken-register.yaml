# The register broken-soc.yaml names, with one of each register finding (tests/cli/test_soc.py).
document:
  id: RFX-BROKEN
  issue: "1"
  spec: {id: GEO-AOCS-GYR-SPEC-0001, issue: "2.0"}  # expect: RFX-SPEC-ISSUE
requests:
  - id: RFW-001
    requirements: [GYR-BIAS-999]  # expect: RFX-UNKNOWN-ID
    requested: 0.02 deg/h
    justification: Heritage unit.
    status: accepted
    decided_by: C. Ustomer
    decided_on: "2026-12-01"
  - id: RFW-002
    requirements: [GYR-BIAS-050]
    requested: 0.02 deg/h
    justification: Heritage unit.
    status: rejected
    decided_by: C. Ustomer
    decided_on: "2026-12-01"
  - id: RFD-001
    requirements: [GYR-BIAS-070]
    clauses: [9.9.9z]  # expect: RFX-UNKNOWN-ID
    requested: an analysis instead of a test
    justification: The life test would take 15 years.
    status: proposed
