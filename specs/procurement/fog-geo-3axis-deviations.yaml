# yaml-language-server: $schema=../../schemas/deviations.schema.json
#
# Example register of requests for deviation (RFD, asked before the fact) and waiver (RFW, asked
# after a non-conformance) against the GEO spec, as the customer has decided them. The
# statement of compliance beside it (fog-geo-3axis-soc.yaml) refers to these ids. An accepted
# waiver closes a non-compliance as "compliant with waiver" in the roll-up of `verify --soc`;
# a rejected or proposed request changes nothing.
document:
  id: EGS-RFX-0001
  issue: "3"
  spec: {id: GEO-AOCS-GYR-SPEC-0001, issue: "2.1"}

requests:
  - id: RFW-001
    title: Relative alignment thermal sensitivity above 3 arcsec
    requirements: [GYR-MIS-120]
    requested: 3.5 arcsec
    justification: >-
      The qualification model shows a relative alignment sensitivity of about 3.4 arcsec over
      -20 to 60 degC. The platform's star trackers recalibrate the gyro axes every orbit, and
      the AOCS pointing budget keeps a margin of 0.8 arcsec over the 3.5 arcsec requested.
    status: accepted
    decided_by: P. Martin (Example Satellite Prime, AOCS)
    decided_on: "2026-12-14"

  - id: RFW-002
    title: Bias stability over the life
    requirements: [GYR-BIAS-080]
    requested: 0.02 deg/h
    justification: >-
      The bias drifts by up to 0.017 deg/h over the qualification campaign; an in-orbit bias
      estimation by the AOCS filter would absorb it.
    status: rejected
    decided_by: P. Martin (Example Satellite Prime, AOCS)
    decided_on: "2026-12-14"

  - id: RFD-001
    title: Start-up rate error within the first second
    requirements: [GYR-START-020]
    clauses: [4.3.1b]
    requested: >-
      The first valid rate meets 1 % of the applied rate (or 0.5 deg/h) from 1 s after the
      validity flag is raised, not from the flag itself.
    justification: >-
      The closed-loop electronics settle within 0.8 s of the flag; the AOCS does not use the
      gyro before 2 s after switch-on.
    status: proposed

  - id: RFW-003
    title: Bias switch-on repeatability
    requirements: [GYR-BIAS-030]
    requested: 0.008 deg/h
    justification: >-
      The switch-on repeatability of the qualification model is 0.0075 deg/h; the AOCS
      estimates the bias after each switch-on within its first orbit.
    status: proposed

  - id: RFW-004
    title: Anti-aliasing template at 6.25 Fr
    requirements: [GYR-AA-010]
    requested: an attenuation of -13.9 dB at 6.25 Fr instead of -14 dB
    justification: >-
      The second-order filter misses the template point by 0.1 dB; the aliased noise it lets
      through is below the quantisation of the output.
    status: proposed
