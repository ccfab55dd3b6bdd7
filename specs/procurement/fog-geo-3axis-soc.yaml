# yaml-language-server: $schema=../../schemas/soc.schema.json
#
# Example statement of compliance: the supplier of the Astrix 120-class FOG answers the GEO
# spec (specs/fog-geo-3axis.yaml) item by item. `make demo` rolls it up over the simulated
# qualification campaign with the register beside it (fog-geo-3axis-deviations.yaml): one
# answer disagrees with the verdict (GYR-BIAS-010), one non-compliance is closed by an
# accepted waiver (GYR-MIS-120, RFW-001), one waiver was rejected (GYR-BIAS-080, RFW-002), two
# await a decision (RFW-003, RFW-004), and analysis EGS-TN-0042 awaits the customer's acceptance
# (GYR-TIME-010).
document:
  id: EGS-SOC-0001
  issue: "1"
  supplier: Example Gyro Supplier
  date: "2026-12-08"
  spec: {id: GEO-AOCS-GYR-SPEC-0001, issue: "2.1"}
  deviations: fog-geo-3axis-deviations.yaml

requirements:
  # Compensated bias over T (5.4.2.2.2a)
  - {id: GYR-BIAS-010, compliance: C, comment: "Compensated bias of the Astrix 120 class, 0.005 deg/h in qualification"}
  # Uncompensated bias over T (5.4.2.2.2b)
  - {id: GYR-BIAS-020, compliance: C}
  # Bias switch-on to switch-on repeatability (5.4.2.2.3a)
  - {id: GYR-BIAS-030, compliance: NC, comment: "Switch-on repeatability found at 0.0075 deg/h on the qualification model", requests: [RFW-003]}
  # Bias repeatability over mechanical environment (5.4.2.2.3b)
  - {id: GYR-BIAS-040, compliance: C}
  # Bias repeatability over thermal vacuum cycling (5.4.2.2.3c)
  - {id: GYR-BIAS-050, compliance: C}
  # Bias repeatability over irradiation (5.4.2.2.3d)
  - {id: GYR-BIAS-060, compliance: C}
  # Largest bias over the life (5.4.2.2.4a)
  - {id: GYR-BIAS-070, compliance: C, comment: "by analysis, EGS-AN-0012"}
  # Bias stability over a period (5.4.2.2.4b)
  - {id: GYR-BIAS-080, compliance: NC, comment: "Bias stability over the life exceeds 0.005 deg/h on the worst axis", requests: [RFW-002]}
  # Bias change over a temperature range (5.4.2.2.5a)
  - {id: GYR-BIAS-090, compliance: C}
  # Bias sensitivity to a temperature slope (5.4.2.2.5b)
  - {id: GYR-BIAS-100, compliance: C}
  # Bias sensitivity to magnetic flux density (5.4.2.2.6a)
  - {id: GYR-BIAS-110, compliance: C}
  # Bias sensitivity to specific force (5.4.2.2.6b)
  - {id: GYR-BIAS-120, compliance: C}
  # Bias change under micro-vibration (5.4.2.2.6c)
  - {id: GYR-BIAS-130, compliance: C}
  # Allan deviation template (5.4.3.2a.2)
  - {id: GYR-NOISE-010, compliance: C}
  # One-sided rate PSD template (5.4.3.2a.1)
  - {id: GYR-NOISE-020, compliance: C}
  # Angular white noise at a sampling frequency (5.4.3.2b.1)
  - {id: GYR-NOISE-030, compliance: C}
  # Angle quantisation noise Q (5.4.3.2b.2)
  - {id: GYR-NOISE-040, compliance: C}
  # Angular random walk N (5.4.3.2b.3)
  - {id: GYR-NOISE-050, compliance: C}
  # Bias instability (rate flicker) B (5.4.3.2b.4)
  - {id: GYR-NOISE-060, compliance: C}
  # Rate random walk K (5.4.3.2b.5)
  - {id: GYR-NOISE-070, compliance: C}
  # Rate ramp R (5.4.3.2b.6)
  - {id: GYR-NOISE-080, compliance: C}
  # Integrated angle noise over a period (5.4.3.2b)
  - {id: GYR-NOISE-090, compliance: C}
  # Compensated scale factor initial value accuracy (5.4.4.2.1a)
  - {id: GYR-SF-010, compliance: C}
  # Uncompensated scale factor initial value accuracy (5.4.4.2.1b)
  - {id: GYR-SF-020, compliance: C}
  # Measurement deadband limits and largest error (5.4.4.2.2a)
  - {id: GYR-SF-030, compliance: C}
  # Scale factor non-linearity over an input range (5.4.4.2.2b)
  - {id: GYR-SF-040, compliance: C}
  # Scale factor non-linearity at low rates (5.4.4.2.2c)
  - {id: GYR-SF-050, compliance: C}
  # Scale factor switch-on to switch-on repeatability (5.4.4.2.3a)
  - {id: GYR-SF-060, compliance: C}
  # Scale factor repeatability over mechanical environment (5.4.4.2.3c)
  - {id: GYR-SF-070, compliance: C}
  # Scale factor repeatability over thermal vacuum cycling (5.4.4.2.3d)
  - {id: GYR-SF-080, compliance: C}
  # Scale factor repeatability over irradiation (5.4.4.2.3e)
  - {id: GYR-SF-090, compliance: C}
  # Scale factor stability over a period (5.4.4.2.4a)
  - {id: GYR-SF-100, compliance: C}
  # Scale factor change over a temperature range (5.4.4.2.5a)
  - {id: GYR-SF-110, compliance: C}
  # Sensing axis alignment error to the MRF (5.4.5.2.1a)
  - {id: GYR-MIS-010, compliance: C}
  # Alignment error of the axes to one another (5.4.5.2.1b)
  - {id: GYR-MIS-020, compliance: C}
  # Alignment knowledge to the MRF (5.4.5.2.2a)
  - {id: GYR-MIS-030, compliance: C}
  # Alignment knowledge to the ARF at delivery (5.4.5.2.2b)
  - {id: GYR-MIS-040, compliance: C}
  # Absolute alignment repeatability over mechanical environment (5.4.5.2.3a)
  - {id: GYR-MIS-050, compliance: C}
  # Absolute alignment repeatability over thermal vacuum cycling (5.4.5.2.3b)
  - {id: GYR-MIS-060, compliance: C}
  # Relative alignment repeatability over mechanical environment (5.4.5.2.3c)
  - {id: GYR-MIS-070, compliance: C}
  # Relative alignment repeatability over thermal vacuum cycling (5.4.5.2.3d)
  - {id: GYR-MIS-080, compliance: C}
  # Absolute alignment stability over a period (5.4.5.2.4a)
  - {id: GYR-MIS-090, compliance: C}
  # Relative alignment stability over a period (5.4.5.2.4b)
  - {id: GYR-MIS-100, compliance: C}
  # Absolute alignment change over a temperature range (5.4.5.2.5a)
  - {id: GYR-MIS-110, compliance: C}
  # Relative alignment change over a temperature range (5.4.5.2.5b)
  - {id: GYR-MIS-120, compliance: NC, comment: "Relative alignment thermal sensitivity found at 3.4 arcsec over -20 to 60 degC", requests: [RFW-001]}
  # Time tag quantisation (5.4.6.2.1b)
  - {id: GYR-TIME-010, compliance: C, comment: "by analysis, EGS-TN-0042"}
  # Time tag scale factor error (5.4.6.2.1c)
  - {id: GYR-TIME-020, compliance: C}
  # Time tag jitter (5.4.6.2.1d)
  - {id: GYR-TIME-030, compliance: C, comment: "by analysis, EGS-TN-0043"}
  # Delay from synchronisation command to measurement date (5.4.6.2.2a)
  - {id: GYR-TIME-040, compliance: C, comment: "by analysis, EGS-TN-0043"}
  # Latency between data availability and the TM request (5.4.6.2.3a)
  - {id: GYR-TIME-050, compliance: C, comment: "by analysis, EGS-TN-0043"}
  # Latency from measurement date to availability on the bus (5.4.6.2.3b)
  - {id: GYR-TIME-060, compliance: C, comment: "by analysis, EGS-TN-0043"}
  # Longest time from switch-on to valid output (4.3.1a)
  - {id: GYR-START-010, compliance: C}
  # Rate error at the end of start-up (5.4.7.2a)
  - {id: GYR-START-020, compliance: NC, comment: "The first valid rate meets 1 % only from 1 s after the validity flag", requests: [RFD-001]}
  # Longest time from switch-on to full performance (4.4.1a)
  - {id: GYR-WARM-010, compliance: C}
  # Largest integrated drift over warm-up (5.4.8.2a)
  - {id: GYR-WARM-020, compliance: C}
  # Compensated bias over T (5.4.8.2b.1)
  - {id: GYR-WARM-030, compliance: C}
  # Measured output bandwidth (5.4.9.1a)
  - {id: GYR-BW-010, compliance: C}
  # Measured output bandwidth (5.4.9.1a)
  - {id: GYR-BW-020, compliance: C}
  # Measured output bandwidth (5.4.9.1a)
  - {id: GYR-BW-030, compliance: C}
  # Anti-aliasing filter frequency template (5.4.10.2a)
  - {id: GYR-AA-010, compliance: NC, comment: "The filter's attenuation at 6.25 Fr misses the template by 0.3 %", requests: [RFW-004]}
  # Data quantisation (one LSB) (5.4.11.1a)
  - {id: GYR-Q-010, compliance: C}
  # Failure detection coverage (5.4.12.1a)
  - {id: GYR-FDIR-010, compliance: C, comment: "by analysis, EGS-AN-0051"}
  # Performance envelope under a degrading failure (5.4.12.1b)
  - {id: GYR-FDIR-020, compliance: C, comment: "by analysis, EGS-AN-0051"}
  # Risk of false alarm of failure detection (5.4.12.1c)
  - {id: GYR-FDIR-030, compliance: C, comment: "by analysis, EGS-AN-0051"}
  # Stimulation resolution (5.4.13.1a)
  - {id: GYR-STIM-010, compliance: C}
  # Stimulation scale factor error (5.4.13.1a)
  - {id: GYR-STIM-020, compliance: C}

clauses:
  # Measurement mode available (unit, shall)
  - {id: 4.2.1a, compliance: C}
  # Telemetry flags entry into measurement mode (unit, shall)
  - {id: 4.2.1b, compliance: C}
  # Health-check after initialisation (unit, shall)
  - {id: 4.2.1c, compliance: C}
  # Minimum content of the health-check (unit, shall)
  - {id: 4.2.1d, compliance: C}
  # Health-check covers communications (unit, shall)
  - {id: 4.2.1d.1, compliance: C}
  # Health-check covers memories (unit, shall)
  - {id: 4.2.1d.2, compliance: C}
  # Health-check covers the processor (unit, shall)
  - {id: 4.2.1d.3, compliance: C}
  # Health-check covers the detector (unit, shall)
  - {id: 4.2.1d.4, compliance: C}
  # Autonomous entry into measurement mode (unit, shall)
  - {id: 4.2.1e, compliance: C}
  # Safe power-off in any mode (unit, shall)
  - {id: 4.2.1f, compliance: C}
  # Mode status in housekeeping (unit, shall)
  - {id: 4.2.1h, compliance: C}
  # Reset capability (both, shall)
  - {id: 4.2.1i, compliance: C}
  # Operating modes verified by test (supplier, shall)
  - {id: 4.2.2a, compliance: C}
  # Valid data within the start-up duration (unit, shall)
  - {id: 4.3.1a, compliance: C}
  # Start-up performance reached in time (unit, shall)
  - {id: 4.3.1b, compliance: C}
  # Start-up duration measured externally (supplier, shall)
  - {id: 4.3.2a, compliance: C}
  # Start-up tested over temperatures and dynamics (supplier, shall)
  - {id: 4.3.2b, compliance: C}
  # Warm-up performance within the warm-up duration (unit, shall)
  - {id: 4.4.1a, compliance: C}
  # Warm-up duration measured externally (supplier, shall)
  - {id: 4.4.2a, compliance: C}
  # Warm-up tested over temperatures and dynamics (supplier, shall)
  - {id: 4.4.2b, compliance: C}
  # Measurement and housekeeping frequency (unit, shall)
  - {id: 4.5.1a, compliance: C}
  # Each channel dated against a clock (unit, shall)
  - {id: 4.5.1b, compliance: C}
  # Time tag counter never reset on read (unit, shall)
  - {id: 4.5.1c, compliance: C}
  # Output time tagged at collection (unit, shall)
  - {id: 4.5.1d, compliance: C}
  # Synchronous or continuous operation (unit, shall)
  - {id: 4.5.1e, compliance: C}
  # Time correlation in continuous mode (unit, shall)
  - {id: 4.5.1f, compliance: C}
  # Acquisition locked to the interrogation in synchronous mode (unit, shall)
  - {id: 4.5.1g, compliance: C}
  # Choice of two synchronisation signals (unit, shall)
  - {id: 4.5.1i, compliance: C}
  # Synchronisation through the data interface (unit, shall)
  - {id: 4.5.1i.1, compliance: C}
  # Synchronisation by a pulse line (unit, shall)
  - {id: 4.5.1i.2, compliance: C}
  # Timing verified against an external clock (supplier, shall)
  - {id: 4.5.2a, compliance: C}
  # Transformation matrix supplied (supplier, shall)
  - {id: 4.6.1a, compliance: C}
  # Matrix maps sensing axes to the reference frames (supplier, shall)
  - {id: 4.6.1b, compliance: C}
  # Positive scale factor sign convention (unit, shall)
  - {id: 4.6.1c, compliance: C}
  # Alignment and scale factor verification method proposed (both, shall)
  - {id: 4.6.2a, compliance: C}
  # Matrix measured around environmental tests (supplier, shall)
  - {id: 4.6.2b, compliance: C}
  # Acceptance matrix delivered (supplier, shall)
  - {id: 4.6.2c, compliance: C}
  # Housekeeping supports all operations (unit, shall)
  - {id: 4.7.1a, compliance: C}
  # Housekeeping on request (unit, shall)
  - {id: 4.7.1b, compliance: C}
  # Test set-up represents the customer interface (supplier, shall)
  - {id: 4.7.2a, compliance: C}
  # Real-time failure information in housekeeping (unit, shall)
  - {id: 4.8.1a, compliance: C}
  # Detect a single failure that may degrade performance (unit, shall)
  - {id: 4.8.1a.1, compliance: C}
  # Detect loss of function (unit, shall)
  - {id: 4.8.1a.2, compliance: C}
  # Analysis of failures seen by the health status (supplier, shall)
  - {id: 4.8.1b, compliance: C}
  # Failure diagnosis verification method agreed (both, shall)
  - {id: 4.8.2a, compliance: C}
  # Health status and false alarms watched in test (supplier, shall)
  - {id: 4.8.2b, compliance: C}
  # Content of the measurement mode output (unit, shall)
  - {id: 4.9.1a, compliance: C}
  # Measurement data output (unit, shall)
  - {id: 4.9.1a.1, compliance: C}
  # Health status output (unit, shall)
  - {id: 4.9.1a.2, compliance: C}
  # Validity flag output (unit, shall)
  - {id: 4.9.1a.3, compliance: C}
  # Time tag output (unit, shall)
  - {id: 4.9.1a.4, compliance: C}
  # Temperature output (unit, shall)
  - {id: 4.9.1b, compliance: C}
  # Raw and processed data both available (unit, shall)
  - {id: 4.9.1c, compliance: C}
  # Measurement mode verified by test (supplier, shall)
  - {id: 4.9.2a, compliance: C}
  # Test mode available (unit, shall)
  - {id: 4.10.1a, compliance: C}
  # Programmable mode available (unit, shall)
  - {id: 4.10.1c, compliance: C}
  # In-flight protection of test and programmable modes (both, shall)
  - {id: 4.10.1d, compliance: C}
  # Auxiliary modes verified by test (supplier, shall)
  - {id: 4.10.2a, compliance: C}
  # Anti-aliasing filter implemented (unit, shall)
  - {id: 4.11.1a, compliance: C}
  # Performance with and without a switchable filter (supplier, shall)
  - {id: 4.11.1c, compliance: C}
  # Anti-aliasing verified by test (supplier, shall)
  - {id: 4.11.2a, compliance: C}
  # Electrical stimulation through a test connector (unit, shall)
  - {id: 4.12.1a, compliance: C}
  # Stimulation matches the customer acquisition rate (unit, shall)
  - {id: 4.12.1b, compliance: C}
  # Stimulation EGSE (supplier, shall)
  - {id: 4.12.1d, compliance: C}
  # Stimulation disabled in flight (unit, shall)
  - {id: 4.12.1e, compliance: C}
  # Stimulation verified against the stimuli (supplier, shall)
  - {id: 4.12.2a, compliance: C}
  # Maintenance defined by the supplier (supplier, shall)
  - {id: 4.13.1d, compliance: C}
  # Lifetime verification method agreed (both, shall)
  - {id: 4.13.2a, compliance: C}
  # Worst case taken from the worst sensor (supplier, shall)
  - {id: 5.1.2a, compliance: C}
  # Statistical ensemble characterised and agreed (both, shall)
  - {id: 5.1.2b, compliance: C}
  # Performance assessed at agreed EOL conditions (both, shall)
  - {id: 5.1.2c, compliance: C}
  # Test method justified (supplier, shall)
  - {id: 5.2a, compliance: C}
  # Post-processing of raw test data validated (supplier, shall)
  - {id: 5.2b, compliance: C}
  # Test equipment accuracy agreed (both, shall)
  - {id: 5.2c, compliance: C}
  # Success criteria from requirements and set-up budget (supplier, shall)
  - {id: 5.2d, compliance: C}
  # Test inputs give the needed observability (supplier, shall)
  - {id: 5.2e, compliance: C}
  # Processing tools validated on reference data (supplier, shall)
  - {id: 5.2f, compliance: C}
  # Earth rate accounted for in tests (supplier, shall)
  - {id: 5.2g, compliance: C}
  # Separate or combined performance tests (supplier, shall)
  - {id: 5.2h, compliance: C}
  # Calibration before and after environmental tests (supplier, shall)
  - {id: 5.2i, compliance: C}
  # Stable compensation parameters (unit, shall)
  - {id: 5.2j, compliance: C}
  # Thermal sensitivity verified over the specified range (supplier, shall)
  - {id: 5.2l, compliance: C}
  # Testability limits declared and agreed (both, shall)
  - {id: 5.2m, compliance: C}
  # Bias test long enough for the confidence asked (supplier, shall)
  - {id: 5.4.2.3.2a, compliance: C}
  # Observation time consistent with the accuracy asked (supplier, shall)
  - {id: 5.4.2.3.2b, compliance: C}
  # Bias repeatability validated by test (supplier, shall)
  - {id: 5.4.2.3.2c, compliance: C}
  # Procedure for switch-on bias repeatability (supplier, shall)
  - {id: 5.4.2.3.2d, compliance: C}
  # Procedure for bias repeatability over an environment (supplier, shall)
  - {id: 5.4.2.3.2e, compliance: C}
  # Procedure for bias stability (supplier, shall)
  - {id: 5.4.2.3.2f, compliance: C}
  # Bias sensitivities measured in a stable state (supplier, shall)
  - {id: 5.4.2.3.2g, compliance: C}
  # Thermal gradient sensitivity from ramps both ways (supplier, shall)
  - {id: 5.4.2.3.2h, compliance: C}
  # Noise coefficients met (unit, shall)
  - {id: 5.4.3.2b, compliance: C}
  # Angular white noise at a sampling frequency (unit, shall)
  - {id: 5.4.3.2b.1, compliance: C}
  # Angle quantisation noise Q (unit, shall)
  - {id: 5.4.3.2b.2, compliance: C}
  # Angular random walk N (unit, shall)
  - {id: 5.4.3.2b.3, compliance: C}
  # Bias instability B (unit, shall)
  - {id: 5.4.3.2b.4, compliance: C}
  # Rate random walk K (unit, shall)
  - {id: 5.4.3.2b.5, compliance: C}
  # Rate ramp R (unit, shall)
  - {id: 5.4.3.2b.6, compliance: C}
  # Noise measured in ground tests (supplier, shall)
  - {id: 5.4.3.3a, compliance: C}
  # Coefficients from Allan variance or PSD (supplier, shall)
  - {id: 5.4.3.3b, compliance: C}
  # Allan test duration sized by the confidence (supplier, shall)
  - {id: 5.4.3.3c, compliance: C}
  # PSD test duration from resolution and averaging (supplier, shall)
  - {id: 5.4.3.3d, compliance: C}
  # Scale factor measured on a motion table (supplier, shall)
  - {id: 5.4.4.3a, compliance: C}
  # Both signs of rate in the test sequence (supplier, shall)
  - {id: 5.4.4.3b, compliance: C}
  # Bias and applied rate known in the estimate (supplier, shall)
  - {id: 5.4.4.3c, compliance: C}
  # External time reference for the estimate (supplier, shall)
  - {id: 5.4.4.3d, compliance: C}
  # Gyro time tag not used for the estimate (supplier, shall)
  - {id: 5.4.4.3e, compliance: C}
  # How the uncompensated scale factor is computed (supplier, shall)
  - {id: 5.4.4.3f, compliance: C}
  # How the compensated scale factor is computed (supplier, shall)
  - {id: 5.4.4.3g, compliance: C}
  # Whole input range covered (supplier, shall)
  - {id: 5.4.4.3h, compliance: C}
  # Deadband verified with fine rate steps (supplier, shall)
  - {id: 5.4.4.3i, compliance: C}
  # Procedure for switch-on scale factor repeatability (supplier, shall)
  - {id: 5.4.4.3j, compliance: C}
  # Procedure for scale factor repeatability over an environment (supplier, shall)
  - {id: 5.4.4.3k, compliance: C}
  # Procedure for scale factor stability (supplier, shall)
  - {id: 5.4.4.3l, compliance: C}
  # Scale factor sensitivity measured in a stable state (supplier, shall)
  - {id: 5.4.4.3m, compliance: C}
  # Calibration set-up accuracy verified first (supplier, shall)
  - {id: 5.4.4.3n, compliance: C}
  # Alignment errors as half-cone values (both, shall)
  - {id: 5.4.5.1b, compliance: C}
  # Misalignment verified by test (supplier, shall)
  - {id: 5.4.5.1d, compliance: C}
  # Alignment measured on a motion table (supplier, shall)
  - {id: 5.4.5.3a, compliance: C}
  # Bias, scale factor and applied rate known in the estimate (supplier, shall)
  - {id: 5.4.5.3b, compliance: C}
  # Procedure for alignment repeatability over an environment (supplier, shall)
  - {id: 5.4.5.3c, compliance: C}
  # Procedure for alignment stability (supplier, shall)
  - {id: 5.4.5.3d, compliance: C}
  # Alignment sensitivity measured in a stable state (supplier, shall)
  - {id: 5.4.5.3e, compliance: C}
  # Calibration set-up accuracy verified before alignment (supplier, shall)
  - {id: 5.4.5.3f, compliance: C}
  # Time tag with the output data (unit, shall)
  - {id: 5.4.6.2.1a, compliance: C}
  # Datation and latency verified by analysis (supplier, should)
  - {id: 5.4.6.3a, compliance: C}
  # Time tag scale factor by test (supplier, may)
  - {id: 5.4.6.3b, compliance: C}
  # Start-up performance tested over range and environment (supplier, shall)
  - {id: 5.4.7.3a, compliance: C}
  # Warm-up performance verified by test (supplier, shall)
  - {id: 5.4.8.3a, compliance: C}
  # Warm-up tested in a stable environment (supplier, shall)
  - {id: 5.4.8.3b, compliance: C}
  # Warm-up figures verified like the steady ones (supplier, shall)
  - {id: 5.4.8.3c, compliance: C}
  # Bandwidth tested with sine inputs (supplier, shall)
  - {id: 5.4.9.2a, compliance: C}
  # Anti-aliasing verified by test (supplier, shall)
  - {id: 5.4.10.3a, compliance: C}
  # Data quantisation verified by test (supplier, shall)
  - {id: 5.4.11.2a, compliance: C}
  # Failure detection verified by analysis (supplier, should)
  - {id: 5.4.12.2a, compliance: C}
  # Stimulation performance verified by test (supplier, shall)
  - {id: 5.4.13.2a, compliance: C}
  # FMM follows the Annex A DRD (supplier, shall)
  - {id: 5.5b, compliance: C}
  # FMM represents the real performance (supplier, shall)
  - {id: 5.5c, compliance: C}
  # FMM takes environmental parameters (supplier, shall)
  - {id: 5.5d, compliance: C}
  # FMM covers every specified error (supplier, shall)
  - {id: 5.5e, compliance: C}
  # Content of the FMM (supplier, shall)
  - {id: 5.5f, compliance: C}
  # Stimuli (supplier, shall)
  - {id: 5.5f.1, compliance: C}
  # Projection into the reference frames (supplier, shall)
  - {id: 5.5f.2, compliance: C}
  # Measurement deadband (supplier, shall)
  - {id: 5.5f.3, compliance: C}
  # Anti-aliasing filter (supplier, shall)
  - {id: 5.5f.4, compliance: C}
  # Integration and sampling (supplier, shall)
  - {id: 5.5f.5, compliance: C}
  # Datation error (supplier, shall)
  - {id: 5.5f.6, compliance: C}
  # Delays (supplier, shall)
  - {id: 5.5f.7, compliance: C}
  # Misalignment and scale factor error (supplier, shall)
  - {id: 5.5f.8, compliance: C}
  # Bias (supplier, shall)
  - {id: 5.5f.9, compliance: C}
  # Bias dependence on the environment (supplier, shall)
  - {id: 5.5f.10, compliance: C}
  # Scale factor dependence on the environment (supplier, shall)
  - {id: 5.5f.11, compliance: C}
  # Noise model (supplier, shall)
  - {id: 5.5f.12, compliance: C}
  # Saturation (supplier, shall)
  - {id: 5.5f.13, compliance: C}
  # Functional failures (supplier, shall)
  - {id: 5.5f.14, compliance: C}
  # FMM parameters as single or nominal and worst-case values (supplier, may)
  - {id: 5.5g, compliance: C}
  # Naming convention for FMM parameters (supplier, shall)
  - {id: 5.5h, compliance: C}
  # FMM fidelity validated (supplier, shall)
  - {id: 5.5i, compliance: C}
  # Purpose and context of the FMM description (supplier, shall)
  - {id: A.2.1<1>a, compliance: C}
  # Open issues, assumptions and constraints (supplier, shall)
  - {id: A.2.1<1>b, compliance: C}
  # Model status and limitations (supplier, shall)
  - {id: A.2.1<1>c, compliance: C}
  # Applicable and reference documents listed (supplier, shall)
  - {id: A.2.1<2>a, compliance: C}
  # Glossary and FMM-specific terms (supplier, shall)
  - {id: A.2.1<3>a, compliance: C}
  # Signal chain from inertial rate to outputs (supplier, shall)
  - {id: A.2.1<4>a, compliance: C}
  # Minimum FMM outputs (supplier, shall)
  - {id: A.2.1<4>b, compliance: C}
  # Measured rate and its time (supplier, shall)
  - {id: A.2.1<4>b.1, compliance: C}
  # Health status (supplier, shall)
  - {id: A.2.1<4>b.2, compliance: C}
  # FMM outputs match the clause 4 outputs (supplier, shall)
  - {id: A.2.1<4>c, compliance: C}
  # FMM parameters documented (supplier, shall)
  - {id: A.2.1<4>d, compliance: C}
  # Modelling constraints and implementation issues (supplier, shall)
  - {id: A.2.1<4>e, compliance: C}
  # Expected outputs for given input profiles (supplier, shall)
  - {id: A.2.1<4>f, compliance: C}
  # Development tools named (supplier, shall)
  - {id: A.2.1<5>a, compliance: C}
  # Attachments to the FMM description (supplier, shall)
  - {id: A.2.1<6>a, compliance: C}
  # List of delivered files (supplier, shall)
  - {id: A.2.1<6>a.1, compliance: C}
  # Source listings of the FMM (supplier, shall)
  - {id: A.2.1<6>a.2, compliance: C}

documents:
  # The customer has accepted the design description, the user manual, the test procedures
  # and two analyses; the datation analysis and the FMM description await acceptance.
  - id: EGS-DD-0100
    issue: "3"
    title: Design description of the three-axis FOG
    method: review-of-design
    closes: [4.2.1a, 4.2.1b, 4.2.1c, 4.2.1d, 4.2.1d.1, 4.2.1d.2, 4.2.1d.3, 4.2.1d.4, 4.2.1e, 4.2.1f,
      4.2.1h, 4.3.1b, 4.5.1a, 4.5.1b, 4.5.1c, 4.5.1d, 4.5.1e, 4.5.1f, 4.5.1g, 4.5.1i, 4.5.1i.1,
      4.5.1i.2, 4.6.1c, 4.7.1a, 4.7.1b, 4.8.1a, 4.8.1a.1, 4.8.1a.2, 4.9.1a, 4.9.1a.1, 4.9.1a.2,
      4.9.1a.3, 4.9.1a.4, 4.9.1b, 4.9.1c, 4.10.1a, 4.10.1c, 4.11.1a, 4.12.1a, 4.12.1b, 4.12.1e]
    accepted: {by: "P. Martin (Example Satellite Prime, AOCS)", date: "2026-12-12"}

  - id: EGS-UM-0120
    issue: "2"
    title: User manual and interface control document
    method: inspection
    closes: [4.2.1i, 4.2.2a, 4.3.2a, 4.3.2b, 4.4.2a, 4.4.2b, 4.5.2a, 4.6.1a, 4.6.1b, 4.6.2a, 4.6.2b,
      4.6.2c, 4.7.2a, 4.8.1b, 4.8.2a, 4.8.2b, 4.9.2a, 4.10.1d, 4.10.2a, 4.11.1c, 4.11.2a, 4.12.1d,
      4.12.2a, 4.13.1d, 4.13.2a]
    accepted: {by: "P. Martin (Example Satellite Prime, AOCS)", date: "2026-12-12"}

  - id: EGS-TP-0200
    issue: "2"
    title: Qualification test procedures and test set-up
    method: review-of-design
    closes: [5.1.2a, 5.1.2b, 5.1.2c, 5.2a, 5.2b, 5.2c, 5.2d, 5.2e, 5.2f, 5.2g, 5.2h, 5.2i, 5.2j, 5.2l,
      5.2m, 5.4.2.3.2a, 5.4.2.3.2b, 5.4.2.3.2c, 5.4.2.3.2d, 5.4.2.3.2e, 5.4.2.3.2f, 5.4.2.3.2g,
      5.4.2.3.2h, 5.4.3.3a, 5.4.3.3b, 5.4.3.3c, 5.4.3.3d, 5.4.4.3a, 5.4.4.3b, 5.4.4.3c, 5.4.4.3d,
      5.4.4.3e, 5.4.4.3f, 5.4.4.3g, 5.4.4.3h, 5.4.4.3i, 5.4.4.3j, 5.4.4.3k, 5.4.4.3l, 5.4.4.3m,
      5.4.4.3n, 5.4.5.1b, 5.4.5.1d, 5.4.5.3a, 5.4.5.3b, 5.4.5.3c, 5.4.5.3d, 5.4.5.3e, 5.4.5.3f,
      5.4.6.2.1a, 5.4.6.3a, 5.4.6.3b, 5.4.7.3a, 5.4.8.3a, 5.4.8.3b, 5.4.8.3c, 5.4.9.2a, 5.4.10.3a,
      5.4.11.2a, 5.4.12.2a, 5.4.13.2a, 5.5b, 5.5c, 5.5d, 5.5e, 5.5f, 5.5f.1, 5.5f.2, 5.5f.3,
      5.5f.4, 5.5f.5, 5.5f.6, 5.5f.7, 5.5f.8, 5.5f.9, 5.5f.10, 5.5f.11, 5.5f.12, 5.5f.13, 5.5f.14,
      5.5g, 5.5h, 5.5i]
    accepted: {by: "P. Martin (Example Satellite Prime, AOCS)", date: "2026-12-12"}

  - id: EGS-FMM-0300
    issue: "1"
    title: Functional and performance mathematical model description
    method: analysis
    closes: [A.2.1<1>a, A.2.1<1>b, A.2.1<1>c, A.2.1<2>a, A.2.1<3>a, A.2.1<4>a, A.2.1<4>b, A.2.1<4>b.1,
      A.2.1<4>b.2, A.2.1<4>c, A.2.1<4>d, A.2.1<4>e, A.2.1<4>f, A.2.1<5>a, A.2.1<6>a, A.2.1<6>a.1,
      A.2.1<6>a.2]

  - id: EGS-TN-0042
    issue: "1"
    title: Datation quantisation analysis
    method: analysis
    closes: [GYR-TIME-010]
    value: 0.5 us

  - id: EGS-TN-0043
    issue: "2"
    title: Timing, synchronisation and latency analysis
    method: analysis
    closes: [GYR-TIME-030, GYR-TIME-040, GYR-TIME-050, GYR-TIME-060]
    verdict: compliant
    accepted: {by: "P. Martin (Example Satellite Prime, AOCS)", date: "2026-12-12"}

  - id: EGS-AN-0012
    issue: "4"
    title: EOL bias analysis (ageing and radiation)
    method: analysis
    closes: [GYR-BIAS-070]
    value: 0.04 deg/h
    accepted: {by: "P. Martin (Example Satellite Prime, AOCS)", date: "2026-12-12"}

  - id: EGS-AN-0051
    issue: "1"
    title: FDIR analysis
    method: analysis
    closes: [GYR-FDIR-010, GYR-FDIR-020, GYR-FDIR-030]
    verdict: compliant
    accepted: {by: "P. Martin (Example Satellite Prime, AOCS)", date: "2026-12-12"}
