# The clause catalogue of ECSS-E-ST-60-21C (15 February 2017): one entry per lettered
# requirement of clauses 4.2 to 4.13, 5.1 to 5.5 and Annex A (A.2.1 <1> to <6>), and one per
# numbered sub-item that is a requirement of its own. Clause ids, section numbers and headings
# are facts of the standard; titles and summaries are our own words, never its sentences.
#
# Fields of an entry (ecssgyro/standard/catalogue.py reads them):
#   id                  the clause id as the standard numbers it: 4.2.1d.3, 5.4.2.2.2a, A.2.1<4>b.1
#   title               a few words of our own
#   summary             one or two sentences of our own on what the clause asks
#   kind                functional | performance | verification | general | DRD
#   form                shall | should | may (the verbal form of the clause)
#   actor               who acts: customer (specifies), supplier (provides, proposes, verifies),
#                       unit (the gyro does), both (supplier and customer agree)
#   verification        methods the clause names or implies: test, analysis, review-of-design,
#                       inspection (empty when it names none)
#   fulfilled_by        spec references (docs/spec-vocabulary.md): field:<path>, metric:<name>,
#                       each:<glob>:<attribute>; any one of them covers the clause
#   alternative         a numbered item that is one option of an "either ... or" list
#                       (4.9.1d.1 to .3, 5.4.3.2a.1 to .3): its lettered parent carries the
#                       obligation, the item itself need not be in every spec
#   customer_specifies  the spec must say something for this clause (else "to be specified").
#                       Defaults to true for a customer clause in the shall form that is not an
#                       alternative, and to false otherwise; set explicitly where a unit,
#                       supplier or joint clause leaves a value for the customer to give
#                       (4.3.1a: the start-up duration).
#
# How the fields were judged:
#   kind follows what a clause asks, which is usually, not always, its section's kind
#   (5.4.5.1d is a verification clause among general ones; 4.6.2d is a choice of frame).
#   verification names a method only where the clause prescribes one: tested, measured or
#   estimated from measurements is test, analysis is analysis; a clause that only asks for
#   verification, agreement or a justification names none.
#   "shall be specified" with no one named, in a spec-facing clause, is the customer's.
# Entries sit under their section; an entry's section must be the one its id names.
# Numbered steps of a measurement procedure (5.4.2.3.2d to f, 5.4.4.3j to l, 5.4.5.3c and d)
# belong to their lettered clause and have no entries of their own.

standard:
  id: ECSS-E-ST-60-21C
  title: Gyro terminology and performance specification
  date: "2017-02-15"

sections:
- section: "4"
  heading: Functional requirements

- section: "4.2"
  heading: Operating modes

- section: "4.2.1"
  heading: Operating modes functional requirements
  clauses:
  - id: 4.2.1a
    title: Measurement mode available
    summary: The unit has a mode in which it delivers its inertial measurements.
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1b
    title: Telemetry flags entry into measurement mode
    summary: The telemetry shows without ambiguity the moment the unit leaves start-up and begins measuring.
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1c
    title: Health-check after initialisation
    summary: Once initialisation is over, the unit checks its own health.
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1d
    title: Minimum content of the health-check
    summary: The self check covers at least the four items 4.2.1d.1 to 4.2.1d.4.
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1d.1
    title: Health-check covers communications
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1d.2
    title: Health-check covers memories
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1d.3
    title: Health-check covers the processor
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1d.4
    title: Health-check covers the detector
    summary: The detector check also serves failure diagnosis (4.8).
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1e
    title: Autonomous entry into measurement mode
    summary: After power-on the unit reaches measurement mode by itself, without a command.
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1f
    title: Safe power-off in any mode
    summary: Cutting the power at any moment, whatever the mode, does not harm the unit.
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1g
    title: Mode transitions and transients
    summary: The customer states how the unit moves between its modes and phases and how it behaves during those transitions.
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [field:modes.transitions]
  - id: 4.2.1h
    title: Mode status in housekeeping
    summary: The housekeeping telemetry carries the current mode.
    kind: functional
    form: shall
    actor: unit
  - id: 4.2.1i
    title: Reset capability
    summary: The unit can be reset; supplier and customer define the reset together.
    kind: functional
    form: shall
    actor: both
    customer_specifies: true
    fulfilled_by: [field:modes.reset]

- section: "4.2.2"
  heading: Operating modes verification requirement
  clauses:
  - id: 4.2.2a
    title: Operating modes verified by test
    summary: The mode requirements are tested in both the qualification and the acceptance campaigns.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "4.3"
  heading: Start-up

- section: "4.3.1"
  heading: Start-up functional requirements
  clauses:
  - id: 4.3.1a
    title: Valid data within the start-up duration
    summary: After switch-on, each channel puts valid inertial data on the bus within the specified longest start-up time, whatever the angular rate inside the input range.
    kind: functional
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [metric:start-up.duration]
  - id: 4.3.1b
    title: Start-up performance reached in time
    summary: The start-up performance of 5.4.7 is met no later than the specified longest start-up time.
    kind: functional
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [metric:start-up.duration]

- section: "4.3.2"
  heading: Start-up verification requirements
  clauses:
  - id: 4.3.2a
    title: Start-up duration measured externally
    summary: The start-up time is measured with means outside the unit, not with its own telemetry.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:start-up.duration]
  - id: 4.3.2b
    title: Start-up tested over temperatures and dynamics
    summary: The start-up test spans the full operating temperature range and the full range of dynamics.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "4.4"
  heading: Warm-up

- section: "4.4.1"
  heading: Warm-up functional requirements
  clauses:
  - id: 4.4.1a
    title: Warm-up performance within the warm-up duration
    summary: The warm-up performance of 5.4.8 is reached within a longest time after switch-on, which the spec gives.
    kind: functional
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [metric:warm-up.duration]

- section: "4.4.2"
  heading: Warm-up verification requirements
  clauses:
  - id: 4.4.2a
    title: Warm-up duration measured externally
    summary: The warm-up time is measured with means outside the unit.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:warm-up.duration]
  - id: 4.4.2b
    title: Warm-up tested over temperatures and dynamics
    summary: The warm-up test spans the full operating temperature range and the full range of dynamics.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "4.5"
  heading: Time and frequency, datation and synchronisation

- section: "4.5.1"
  heading: Time and frequency functional requirements
  clauses:
  - id: 4.5.1a
    title: Measurement and housekeeping frequency
    summary: The unit measures, checks validity and samples housekeeping at a frequency the customer sets (from a few Hz to a few tens of Hz).
    kind: functional
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [field:timing.measurement_frequency, field:timing.housekeeping_frequency]
  - id: 4.5.1b
    title: Each channel dated against a clock
    summary: Every channel output carries its own measurement date, referred to an internal or external clock.
    kind: functional
    form: shall
    actor: unit
  - id: 4.5.1c
    title: Time tag counter never reset on read
    summary: A time tag counter keeps counting across reads; the user handles its overflow.
    kind: functional
    form: shall
    actor: unit
  - id: 4.5.1d
    title: Output time tagged at collection
    summary: Outputs are tagged while the data are collected, with a frame counter or a time stamp.
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [field:timing.time_tag]
  - id: 4.5.1e
    title: Synchronous or continuous operation
    summary: The unit works either synchronised to an external request or free-running; the spec says which.
    kind: functional
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [field:timing.operation]
  - id: 4.5.1f
    title: Time correlation in continuous mode
    summary: When free-running, a mechanism links the measurement date of the unit to the on-board time.
    kind: functional
    form: shall
    actor: unit
  - id: 4.5.1g
    title: Acquisition locked to the interrogation in synchronous mode
    summary: When synchronised, the unit acquires its inertial data in step with the external interrogation; the data it then offers are frozen.
    kind: functional
    form: shall
    actor: unit
  - id: 4.5.1h
    title: Accuracy of the interrogation signal
    summary: In synchronous mode the spacecraft interrogation signal meets the timing accuracy that 5.4.6 sets.
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [metric:synchronisation.delay]
  - id: 4.5.1i
    title: Choice of two synchronisation signals
    summary: In synchronous mode the unit lets the user pick the synchronisation source from the two options 4.5.1i.1 and 4.5.1i.2.
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [field:timing.synchronisation_options]
  - id: 4.5.1i.1
    title: Synchronisation through the data interface
    summary: A broadcast or unicast message on the data bus, or a dedicated command on a serial link.
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [field:timing.synchronisation_options]
  - id: 4.5.1i.2
    title: Synchronisation by a pulse line
    summary: A pulse on a dedicated synchronisation link.
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [field:timing.synchronisation_options]

- section: "4.5.2"
  heading: Time and frequency verification requirements
  clauses:
  - id: 4.5.2a
    title: Timing verified against an external clock
    summary: The requirements of 4.5.1 are tested with an external clock as the reference.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "4.6"
  heading: Alignment and scale factor

- section: "4.6.1"
  heading: Alignment and scale factor functional requirements
  clauses:
  - id: 4.6.1a
    title: Transformation matrix supplied
    summary: The supplier delivers the matrix that relates the sensing axes to the reference frame.
    kind: functional
    form: shall
    actor: supplier
    fulfilled_by: [field:configuration.transformation_matrix]
  - id: 4.6.1b
    title: Matrix maps sensing axes to the reference frames
    summary: The matrix takes each sensing axis of each unit into the chosen reference frame or frames (MRF or ARF).
    kind: functional
    form: shall
    actor: supplier
    fulfilled_by: [field:configuration.transformation_matrix]
  - id: 4.6.1c
    title: Positive scale factor sign convention
    summary: A positive rotation about the sensing axis (trigonometric sense) gives a positive increment or a growing cumulated increment.
    kind: functional
    form: shall
    actor: unit

- section: "4.6.2"
  heading: Alignment and scale factor verification requirements
  clauses:
  - id: 4.6.2a
    title: Alignment and scale factor verification method proposed
    summary: The supplier proposes how alignment and scale factor are verified and the customer approves it.
    kind: verification
    form: shall
    actor: both
  - id: 4.6.2b
    title: Matrix measured around environmental tests
    summary: The matrix relative to the MRF is measured before and after every environmental test of qualification and acceptance.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 4.6.2c
    title: Acceptance matrix delivered
    summary: The matrix measured in the acceptance campaign goes to the customer.
    kind: verification
    form: shall
    actor: supplier
  - id: 4.6.2d
    title: Reference frame of the matrix
    summary: The customer chooses whether the matrix refers to the MRF or to the ARF.
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [field:configuration.reference_frame]

- section: "4.7"
  heading: Commandability and observability

- section: "4.7.1"
  heading: Commandability and observability functional requirements
  clauses:
  - id: 4.7.1a
    title: Housekeeping supports all operations
    summary: The periodic housekeeping holds everything needed to monitor and run nominal and contingency operations over the whole mission.
    kind: functional
    form: shall
    actor: unit
  - id: 4.7.1b
    title: Housekeeping on request
    summary: Housekeeping can also be acquired on demand, outside the periodic flow.
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [field:interface.housekeeping_on_request]

- section: "4.7.2"
  heading: Commandability and observability verification requirements
  clauses:
  - id: 4.7.2a
    title: Test set-up represents the customer interface
    summary: The verification test uses a set-up that reproduces the interface the customer specified.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    customer_specifies: true
    fulfilled_by: [field:interface.data_bus]

- section: "4.8"
  heading: Failure diagnosis

- section: "4.8.1"
  heading: Failure diagnosis functional requirements
  clauses:
  - id: 4.8.1a
    title: Real-time failure information in housekeeping
    summary: The housekeeping lets the user see, in real time, the failure cases 4.8.1a.1 and 4.8.1a.2.
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [metric:failure-detection.coverage]
  - id: 4.8.1a.1
    title: Detect a single failure that may degrade performance
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [metric:failure-detection.degraded-envelope]
  - id: 4.8.1a.2
    title: Detect loss of function
    kind: functional
    form: shall
    actor: unit
  - id: 4.8.1b
    title: Analysis of failures seen by the health status
    summary: The supplier delivers an analysis of which possible failures the health status covers.
    kind: functional
    form: shall
    actor: supplier

- section: "4.8.2"
  heading: Failure diagnosis verification requirements
  clauses:
  - id: 4.8.2a
    title: Failure diagnosis verification method agreed
    summary: The supplier proposes how failure diagnosis is verified; the customer agrees to it.
    kind: verification
    form: shall
    actor: both
  - id: 4.8.2b
    title: Health status and false alarms watched in test
    summary: Throughout the gyro tests, the health status and any false failure alarm are monitored without interruption.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:failure-detection.false-alarm]

- section: "4.9"
  heading: Measurement mode

- section: "4.9.1"
  heading: Measurement mode functional requirements
  clauses:
  - id: 4.9.1a
    title: Content of the measurement mode output
    summary: In measurement mode the unit delivers the four items 4.9.1a.1 to 4.9.1a.4.
    kind: functional
    form: shall
    actor: unit
  - id: 4.9.1a.1
    title: Measurement data output
    summary: Rate, angular increment or cumulated angular increment; the spec says which outputs it wants.
    kind: functional
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [field:outputs.*.kind]
  - id: 4.9.1a.2
    title: Health status output
    kind: functional
    form: shall
    actor: unit
  - id: 4.9.1a.3
    title: Validity flag output
    kind: functional
    form: shall
    actor: unit
  - id: 4.9.1a.4
    title: Time tag output
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [field:timing.time_tag]
  - id: 4.9.1b
    title: Temperature output
    summary: The unit reports a measured temperature.
    kind: functional
    form: shall
    actor: unit
  - id: 4.9.1c
    title: Raw and processed data both available
    summary: Where the unit filters or compensates its measurement internally, it gives both the raw and the processed data.
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [field:outputs.*.processing]
  - id: 4.9.1d
    title: Bandwidth for each output
    summary: The spec gives a measurement bandwidth for every output the unit delivers (see 5.4.9).
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [metric:output.bandwidth]
  - id: 4.9.1d.1
    title: Bandwidth of the rate output
    summary: Rate output, raw or filtered.
    kind: functional
    form: shall
    actor: customer
    alternative: true
    fulfilled_by: [metric:output.bandwidth]
  - id: 4.9.1d.2
    title: Bandwidth of the increment output
    summary: Angular increment output, raw or filtered.
    kind: functional
    form: shall
    actor: customer
    alternative: true
    fulfilled_by: [metric:output.bandwidth]
  - id: 4.9.1d.3
    title: Bandwidth of the cumulated increment output
    summary: Cumulated angular increment output, unfiltered.
    kind: functional
    form: shall
    actor: customer
    alternative: true
    fulfilled_by: [metric:output.bandwidth]

- section: "4.9.2"
  heading: Measurement mode verification requirements
  clauses:
  - id: 4.9.2a
    title: Measurement mode verified by test
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "4.10"
  heading: Auxiliary modes

- section: "4.10.1"
  heading: Auxiliary modes functional requirements
  clauses:
  - id: 4.10.1a
    title: Test mode available
    kind: functional
    form: shall
    actor: unit
  - id: 4.10.1b
    title: In-flight use of the test mode
    summary: Where the test mode is to be used in flight, the spec says how.
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [field:modes.test_mode_in_flight]
  - id: 4.10.1c
    title: Programmable mode available
    kind: functional
    form: shall
    actor: unit
  - id: 4.10.1d
    title: In-flight protection of test and programmable modes
    summary: The unit guards the test and programmable modes against misuse in flight, as the user specification asks.
    kind: functional
    form: shall
    actor: both
    customer_specifies: true
    fulfilled_by: [field:modes.misuse_protection]

- section: "4.10.2"
  heading: Auxiliary modes verification requirements
  clauses:
  - id: 4.10.2a
    title: Auxiliary modes verified by test
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "4.11"
  heading: Anti-aliasing filter

- section: "4.11.1"
  heading: Anti-aliasing functional requirements
  clauses:
  - id: 4.11.1a
    title: Anti-aliasing filter implemented
    kind: functional
    form: shall
    actor: unit
  - id: 4.11.1b
    title: Anti-aliasing filter frequency
    summary: The customer sets the frequency of the anti-aliasing filter (its performance is in 5.4.10).
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [field:anti_aliasing.filter_frequency]
  - id: 4.11.1c
    title: Performance with and without a switchable filter
    summary: If the filter can be switched off, performance is assessed in both states and both the raw and the filtered outputs meet the requirements.
    kind: functional
    form: shall
    actor: supplier
    fulfilled_by: [field:anti_aliasing.can_be_disabled]

- section: "4.11.2"
  heading: Anti-aliasing verification requirements
  clauses:
  - id: 4.11.2a
    title: Anti-aliasing verified by test
    summary: Tested with raw and filtered outputs or with stimulation data.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "4.12"
  heading: Stimulation

- section: "4.12.1"
  heading: Stimulation functional requirements
  clauses:
  - id: 4.12.1a
    title: Electrical stimulation through a test connector
    summary: The output can be stimulated electrically, including over a digital link, through a dedicated test connector (performance in 5.4.13).
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [field:interface.test_connector]
  - id: 4.12.1b
    title: Stimulation matches the customer acquisition rate
    summary: Stimulation works with the real-time acquisition frequency of the customer.
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [field:stimulation.acquisition_frequency]
  - id: 4.12.1c
    title: Real-time acquisition for stimulation
    summary: The customer specifies the real-time acquisition used with stimulation.
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [field:stimulation.acquisition_frequency]
  - id: 4.12.1d
    title: Stimulation EGSE
    summary: When test inputs need it, the supplier furnishes electrical ground support equipment.
    kind: functional
    form: shall
    actor: supplier
    fulfilled_by: [field:stimulation.egse]
  - id: 4.12.1e
    title: Stimulation disabled in flight
    kind: functional
    form: shall
    actor: unit

- section: "4.12.2"
  heading: Stimulation verification requirement
  clauses:
  - id: 4.12.2a
    title: Stimulation verified against the stimuli
    summary: In qualification and acceptance, the outputs are compared with the injected stimuli.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "4.13"
  heading: Lifetime and duty cycle

- section: "4.13.1"
  heading: Lifetime and duty cycle functional requirements
  clauses:
  - id: 4.13.1a
    title: Ground life and ground operating time
    summary: The customer gives the years the unit spends on ground and, separately, how long it operates there.
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [field:lifetime.ground.duration, field:lifetime.ground.operating_time]
  - id: 4.13.1b
    title: Transfer and operational life and operating time
    summary: The customer gives the years of transfer and operations and, separately, how long the unit operates in them.
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [field:lifetime.in_orbit.duration, field:lifetime.in_orbit.operating_time]
  - id: 4.13.1c
    title: Number of ON/OFF cycles
    summary: Per channel, the spec gives how many switch cycles occur in ground storage and in transfer and operations.
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [field:lifetime.on_off_cycles.ground, field:lifetime.on_off_cycles.in_orbit]
  - id: 4.13.1d
    title: Maintenance defined by the supplier
    summary: Any maintenance needed on ground or on board is defined by the supplier.
    kind: functional
    form: shall
    actor: supplier
  - id: 4.13.1e
    title: Storage, handling and transport conditions
    summary: The customer gives the ground storage, handling and transport conditions, such as temperature and vibration.
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [field:lifetime.storage]

- section: "4.13.2"
  heading: Lifetime and duty cycle verification requirement
  clauses:
  - id: 4.13.2a
    title: Lifetime verification method agreed
    summary: Supplier and customer agree how lifetime and duty cycle are verified, in view of the technology (life-limited items, wear-out parts).
    kind: verification
    form: shall
    actor: both

- section: "5"
  heading: Performance requirements

- section: "5.1"
  heading: Use of the statistical ensemble

- section: "5.1.2"
  heading: Provisions
  clauses:
  - id: 5.1.2a
    title: Worst case taken from the worst sensor
    summary: A worst-case figure is judged on the worst sensor of the statistical ensemble, not on an average one.
    kind: general
    form: shall
    actor: supplier
  - id: 5.1.2b
    title: Statistical ensemble characterised and agreed
    summary: The supplier describes the ensemble of sensors and observations behind the figures, and the customer agrees to it.
    kind: general
    form: shall
    actor: both
    customer_specifies: true
    fulfilled_by: [field:ensemble.description, field:ensemble.sensors]
  - id: 5.1.2c
    title: Performance assessed at agreed EOL conditions
    summary: Figures are assessed under the end-of-life conditions agreed with the customer, ageing and environment included.
    kind: general
    form: shall
    actor: both
    customer_specifies: true
    fulfilled_by: [field:ensemble.eol]

- section: "5.2"
  heading: Performance verification requirements
  clauses:
  - id: 5.2a
    title: Test method justified
    summary: The supplier justifies the test method used to verify each performance.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.2b
    title: Post-processing of raw test data validated
    summary: The supplier shows that the processing of the raw test data is valid.
    kind: verification
    form: shall
    actor: supplier
  - id: 5.2c
    title: Test equipment accuracy agreed
    summary: Supplier and customer agree that the accuracy of the test equipment is fit for the figures to verify.
    kind: verification
    form: shall
    actor: both
  - id: 5.2d
    title: Success criteria from requirements and set-up budget
    summary: Pass criteria come from the customer figures, allowing for the error budget of the test set-up.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.2e
    title: Test inputs give the needed observability
    summary: Test inputs cover the operational range and give the resolution the requirement needs to be observable.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.2f
    title: Processing tools validated on reference data
    summary: The post-processing tools are validated against reference or simulated data sets.
    kind: verification
    form: shall
    actor: supplier
  - id: 5.2g
    title: Earth rate accounted for in tests
    summary: Earth rotation enters every test, either as an input rate or as a part of the raw measurement; site latitude and unit orientation are known.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.2h
    title: Separate or combined performance tests
    summary: Performance may be verified by one test per requirement or by tests that serve several requirements at once.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.2i
    title: Calibration before and after environmental tests
    summary: The unit is calibrated both before and after the complete set of environmental tests.
    kind: verification
    form: shall
    actor: supplier
  - id: 5.2j
    title: Stable compensation parameters
    summary: The change between the first and the last compensation parameters stays within the performance requirements.
    kind: verification
    form: shall
    actor: unit
  - id: 5.2k
    title: Raw or compensated measurements stated
    summary: The user says whether raw or compensated measurements are the ones used.
    kind: verification
    form: shall
    actor: customer
    fulfilled_by: [field:outputs.*.processing]
  - id: 5.2l
    title: Thermal sensitivity verified over the specified range
    summary: Thermal sensitivities of the gyro errors are verified across the specified temperature range (unit, internal, electronics or sensor temperature).
    kind: verification
    form: shall
    actor: supplier
  - id: 5.2m
    title: Testability limits declared and agreed
    summary: The supplier states the limits of what can be tested and the customer agrees to them.
    kind: verification
    form: shall
    actor: both

- section: "5.3"
  heading: General performance requirements
  clauses:
  - id: 5.3a
    title: Conditions attached to every requirement
    summary: Each requirement, or group of requirements, names the conditions it holds under, from the list 5.3a.1 to 5.3a.11.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:*:conditions]
  - id: 5.3a.1
    title: Ensemble conditions at EOL
    summary: The conditions of the statistical ensemble cover end of life, with the worst cases of 5.3a.1(a) to (c); BOL values may be added.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:ensemble.eol]
  - id: 5.3a.1(a)
    title: Worst-case unit temperature
    summary: The worst unit temperature inside the specified range.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.temperature_range]
  - id: 5.3a.1(b)
    title: Worst-case temperature slope
    summary: The worst rate of temperature change inside the specified range.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.temperature_slope]
  - id: 5.3a.1(c)
    title: Worst-case radiation flux
    summary: The worst radiation flux inside the specified range.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.radiation]
  - id: 5.3a.2
    title: Input rate limit and measurement ranges
    summary: The largest input rate and the measurement range or ranges the figures hold over.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.input_range, field:conditions.*.measurement_ranges]
  - id: 5.3a.3
    title: Largest linear acceleration
    summary: The largest linear acceleration under which the figures hold.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.max_linear_acceleration]
  - id: 5.3a.4
    title: Deadband limit
    summary: The deadband limit assumed by the figures.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.deadband_limit]
  - id: 5.3a.5
    title: Launch loads
    summary: The launch loads the unit sees before the figures apply.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.launch_loads]
  - id: 5.3a.6
    title: Transition from 1 g to 0 g
    summary: Effects of moving from ground gravity to weightlessness.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.gravity_transition]
  - id: 5.3a.7
    title: Single event effects
    summary: The single event effects the figures allow for.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.see]
  - id: 5.3a.8
    title: Warm-up effect
    summary: How the warm-up of the unit enters the figures.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.warm_up_effect]
  - id: 5.3a.9
    title: Power line variation
    summary: The variation of the supply line the figures allow for.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.power_line_variation]
  - id: 5.3a.10
    title: Ageing
    summary: The ageing the figures allow for, up to end of life.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.ageing]
  - id: 5.3a.11
    title: Other environments
    summary: Further environmental effects such as micro-vibration, shock and magnetic field.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.other_environment]
  - id: 5.3b
    title: PSD single- or double-sided
    summary: The customer says whether power spectral densities are one-sided or two-sided; one-sided is the recommended choice.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:psd_sidedness]

- section: "5.4"
  heading: General performance metrics

- section: "5.4.2"
  heading: Bias

- section: "5.4.2.1"
  heading: General requirements
  clauses:
  - id: 5.4.2.1a
    title: Confidence level of the bias
    summary: Every bias requirement states the confidence level of its figure, its own or from the spec defaults.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:bias.*:confidence_level]
  - id: 5.4.2.1b
    title: Statistical interpretation of the bias
    summary: Temporal, ensemble or mixed, for every bias figure.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:bias.*:statistical_interpretation]
  - id: 5.4.2.1c
    title: Temperature range of the bias
    summary: Every bias figure holds for a stated temperature range. The observation time stays inside the Allan analysis window.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:bias.*:conditions]

- section: "5.4.2.2"
  heading: Bias performance requirements

- section: "5.4.2.2.1"
  heading: General
  clauses:
  - id: 5.4.2.2.1a
    title: Bias on compensated or uncompensated output
    summary: The customer says whether the bias figures refer to the compensated or to the uncompensated output.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.compensated, metric:bias.uncompensated]

- section: "5.4.2.2.2"
  heading: Bias value
  clauses:
  - id: 5.4.2.2.2a
    title: Compensated bias over T
    summary: Largest compensated bias averaged over an observation time T, with its performance type (maximum, 1 sigma, 68 % or peak to peak).
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.compensated]
  - id: 5.4.2.2.2b
    title: Uncompensated bias over T
    summary: Largest uncompensated bias averaged over an observation time T, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.uncompensated]
  - id: 5.4.2.2.2c
    title: Observation time T of the bias
    summary: The customer gives T; several values, each with its conditions, are allowed.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [each:bias.*compensated:observation_time]

- section: "5.4.2.2.3"
  heading: Bias repeatability
  clauses:
  - id: 5.4.2.2.3a
    title: Switch-on to switch-on bias repeatability
    summary: Bias change between two power cycles, with its performance type; the off and on durations are given.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.repeatability.switch-on]
  - id: 5.4.2.2.3b
    title: Bias repeatability over mechanical environment
    summary: Bias change from before to after the mechanical tests, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.repeatability.mechanical]
  - id: 5.4.2.2.3c
    title: Bias repeatability over thermal vacuum
    summary: Bias change from before to after thermal vacuum cycling, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.repeatability.thermal-vacuum]
  - id: 5.4.2.2.3d
    title: Bias repeatability over irradiation
    summary: Bias change from before to after irradiation, with its performance type. Repeatabilities may be merged into one figure.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.repeatability.irradiation]

- section: "5.4.2.2.4"
  heading: Bias stability
  clauses:
  - id: 5.4.2.2.4a
    title: Largest bias over the life
    summary: One maximum rate bias that holds for the whole life.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.max-over-life]
  - id: 5.4.2.2.4b
    title: Bias stability over a period
    summary: Bias variation over a stated period (hours to months), with its performance type and the environment between the bias estimates.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.stability]

- section: "5.4.2.2.5"
  heading: Bias thermal sensitivity
  clauses:
  - id: 5.4.2.2.5a
    title: Bias change over the operating temperature range
    summary: Bias variation across the operating temperatures, or across sub-ranges of them, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.thermal-sensitivity]
  - id: 5.4.2.2.5b
    title: Bias sensitivity to thermal gradient
    summary: Bias response to a temperature gradient inside a given temperature range, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.thermal-gradient-sensitivity]
  - id: 5.4.2.2.5c
    title: Temperature range and gradient as general conditions
    summary: The operating temperature range and the spatial or temporal gradient are given once, among the general environmental conditions.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.temperature_range, field:conditions.*.temperature_slope]

- section: "5.4.2.2.6"
  heading: Other Bias sensitivity
  clauses:
  - id: 5.4.2.2.6a
    title: Bias sensitivity to magnetic field
    summary: Bias response to magnetic flux density over a range the customer gives, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.magnetic-sensitivity]
  - id: 5.4.2.2.6b
    title: Bias sensitivity to specific force
    summary: Bias response to specific force over a range the customer gives, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.specific-force-sensitivity]
  - id: 5.4.2.2.6c
    title: Bias sensitivity to micro-vibration
    summary: Bias response inside the stated micro-vibration environment, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:bias.microvibration-sensitivity]

- section: "5.4.2.3"
  heading: Bias verification

- section: "5.4.2.3.2"
  heading: Bias verification requirements
  clauses:
  - id: 5.4.2.3.2a
    title: Bias test long enough for the confidence asked
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.2.3.2b
    title: Observation time consistent with the accuracy asked
    summary: In each test, T is chosen, with a justification, to match the bias accuracy needed; noise should stay below a third, ideally a tenth, of the criterion.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.2.3.2c
    title: Bias repeatability validated by test
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:bias.repeatability.*]
  - id: 5.4.2.3.2d
    title: Procedure for switch-on bias repeatability
    summary: Estimate the bias once stabilised after warm-up, switch off until the off state is stable, switch on, and estimate it again after start-up and warm-up.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:bias.repeatability.switch-on]
  - id: 5.4.2.3.2e
    title: Procedure for bias repeatability over an environment
    summary: Estimate the bias once stabilised, apply the mechanical, thermal or irradiation test with the on/off state specified, and estimate it again once stabilised.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:bias.repeatability.mechanical, metric:bias.repeatability.thermal-vacuum, metric:bias.repeatability.irradiation]
  - id: 5.4.2.3.2f
    title: Procedure for bias stability
    summary: Estimate the bias at intervals, in a stabilised state, over the periods set in 5.4.2.2.2 (value) and 5.4.2.2.4 (stability), and derive the stability from all those estimates.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:bias.stability, metric:bias.max-over-life]
  - id: 5.4.2.3.2g
    title: Bias sensitivities measured in a stable state
    summary: Except the thermal gradient one, bias sensitivities are measured in a stable environment once the gyro has settled to the accuracy of the test plan.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:bias.thermal-sensitivity, metric:bias.magnetic-sensitivity, metric:bias.specific-force-sensitivity, metric:bias.microvibration-sensitivity]
  - id: 5.4.2.3.2h
    title: Thermal gradient sensitivity from ramps both ways
    summary: Measured during temperature ramps with rising and falling slopes inside the specified range.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:bias.thermal-gradient-sensitivity]

- section: "5.4.3"
  heading: Noise

- section: "5.4.3.1"
  heading: General requirements
  clauses:
  - id: 5.4.3.1a
    title: Confidence level of the noise terms
    summary: Every noise requirement states the confidence level of its figure, its own or from the spec defaults.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:noise.*:confidence_level]
  - id: 5.4.3.1b
    title: Statistical interpretation of the noise terms
    summary: Temporal, ensemble or mixed, for every noise figure.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:noise.*:statistical_interpretation]
  - id: 5.4.3.1c
    title: Noise specified under the general conditions
    summary: Noise figures hold under the general performance conditions of 5.3 that apply to them.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:noise.*:conditions]

- section: "5.4.3.2"
  heading: Noise performance requirements
  clauses:
  - id: 5.4.3.2a
    title: Noise of each channel
    summary: The customer specifies the noise of every channel in one of three ways, 5.4.3.2a.1 to 5.4.3.2a.3.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:noise.psd-template, metric:noise.adev-template, metric:noise.awn, metric:noise.quantisation, metric:noise.arw, metric:noise.bias-instability, metric:noise.rrw, metric:noise.rate-ramp]
  - id: 5.4.3.2a.1
    title: One-sided PSD template
    summary: A template of the one-sided rate PSD against frequency.
    kind: performance
    form: shall
    actor: customer
    alternative: true
    fulfilled_by: [metric:noise.psd-template]
  - id: 5.4.3.2a.2
    title: Allan deviation template
    summary: A template of the Allan deviation against cluster time.
    kind: performance
    form: shall
    actor: customer
    alternative: true
    fulfilled_by: [metric:noise.adev-template]
  - id: 5.4.3.2a.3
    title: Noise contributors of 5.4.3.2b
    summary: Separate maxima for the noise coefficients listed in 5.4.3.2b.
    kind: performance
    form: shall
    actor: customer
    alternative: true
    fulfilled_by: [metric:noise.awn, metric:noise.quantisation, metric:noise.arw, metric:noise.bias-instability, metric:noise.rrw, metric:noise.rate-ramp]
  - id: 5.4.3.2b
    title: Noise coefficients met
    summary: Whichever form 5.4.3.2a takes, the unit also meets the customer maxima 5.4.3.2b.1 to 5.4.3.2b.6; terms that do not matter for the technology or mission may be left out. Integrated noise over a period or band may be added.
    kind: performance
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [metric:noise.awn, metric:noise.quantisation, metric:noise.arw, metric:noise.bias-instability, metric:noise.rrw, metric:noise.rate-ramp, metric:noise.integrated, metric:noise.integrated-psd]
  - id: 5.4.3.2b.1
    title: Angular white noise at a sampling frequency
    summary: Largest angular white noise, for a sampling frequency the customer sets.
    kind: performance
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [metric:noise.awn]
  - id: 5.4.3.2b.2
    title: Angle quantisation noise Q
    summary: Largest angle quantisation noise coefficient.
    kind: performance
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [metric:noise.quantisation]
  - id: 5.4.3.2b.3
    title: Angular random walk N
    summary: Largest angular random walk coefficient (white rate noise).
    kind: performance
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [metric:noise.arw]
  - id: 5.4.3.2b.4
    title: Bias instability B
    summary: Largest rate flicker (bias instability) coefficient.
    kind: performance
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [metric:noise.bias-instability]
  - id: 5.4.3.2b.5
    title: Rate random walk K
    summary: Largest rate random walk coefficient.
    kind: performance
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [metric:noise.rrw]
  - id: 5.4.3.2b.6
    title: Rate ramp R
    summary: Largest rate ramp coefficient.
    kind: performance
    form: shall
    actor: unit
    customer_specifies: true
    fulfilled_by: [metric:noise.rate-ramp]

- section: "5.4.3.3"
  heading: Noise performance verification requirements
  clauses:
  - id: 5.4.3.3a
    title: Noise measured in ground tests
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.3.3b
    title: Coefficients from Allan variance or PSD
    summary: The noise model coefficients come from measured Allan variances or one-sided PSDs.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:noise.*]
  - id: 5.4.3.3c
    title: Allan test duration sized by the confidence
    summary: The length of an Allan variance test follows from the confidence asked; for 25 % error it is at least nine times the longest cluster time.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:noise.adev-template]
  - id: 5.4.3.3d
    title: PSD test duration from resolution and averaging
    summary: The length of a PSD test follows from the frequency resolution and the number of spectra averaged.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:noise.psd-template]

- section: "5.4.4"
  heading: Scale factor error

- section: "5.4.4.1"
  heading: General requirements
  clauses:
  - id: 5.4.4.1a
    title: Confidence level of the scale factor error
    summary: Every scale factor requirement states the confidence level of its figure, its own or from the spec defaults.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:scale-factor.*:confidence_level]
  - id: 5.4.4.1b
    title: Statistical interpretation of the scale factor error
    summary: Temporal, ensemble or mixed, for every scale factor figure.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:scale-factor.*:statistical_interpretation]
  - id: 5.4.4.1c
    title: Scale factor error under the general conditions
    summary: Scale factor figures hold under the general performance conditions that apply to them; 5.4.4 treats no random part.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:scale-factor.*:conditions]

- section: "5.4.4.2"
  heading: Scale factor performance requirements

- section: "5.4.4.2.1"
  heading: Scale factor initial value
  clauses:
  - id: 5.4.4.2.1a
    title: Compensated initial scale factor
    summary: The nominal scale factor of the compensated output at the start, with the accuracy of 5.4.4.2.1c.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.compensated]
  - id: 5.4.4.2.1b
    title: Uncompensated initial scale factor
    summary: The nominal scale factor of the raw output at the start, with the accuracy of 5.4.4.2.1c.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.uncompensated]
  - id: 5.4.4.2.1c
    title: Accuracy of the initial scale factor
    summary: The customer gives the accuracy to which the initial value has to be known.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.*compensated]

- section: "5.4.4.2.2"
  heading: Deadband
  clauses:
  - id: 5.4.4.2.2a
    title: Deadband limits and largest error
    summary: The rate limits of the deadband and the largest error inside it, which covers non-linearity within the deadband.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.deadband]
  - id: 5.4.4.2.2b
    title: Scale factor non-linearity per input range
    summary: Non-linearity error with its performance type, for each stated range of input rates.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.non-linearity]
  - id: 5.4.4.2.2c
    title: Non-linearity at low rates
    summary: Non-linearity error with its performance type for low rates just outside the deadband; the range may be set narrower than the deadband.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.low-rate-non-linearity]

- section: "5.4.4.2.3"
  heading: Scale factor repeatability
  clauses:
  - id: 5.4.4.2.3a
    title: Switch-on to switch-on scale factor repeatability
    summary: Scale factor change between two power cycles, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.repeatability.switch-on]
  - id: 5.4.4.2.3b
    title: Off and on durations of the switch-on test
    summary: The switch-on repeatability figure states how long the unit stays off and then on.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [each:scale-factor.repeatability.switch-on:off_duration, each:scale-factor.repeatability.switch-on:on_duration]
  - id: 5.4.4.2.3c
    title: Scale factor repeatability over mechanical environment
    summary: Scale factor change across the mechanical tests, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.repeatability.mechanical]
  - id: 5.4.4.2.3d
    title: Scale factor repeatability over thermal vacuum
    summary: Scale factor change across thermal vacuum cycling, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.repeatability.thermal-vacuum]
  - id: 5.4.4.2.3e
    title: Scale factor repeatability over irradiation
    summary: Scale factor change across irradiation, with its performance type. Repeatabilities may be merged into one figure.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.repeatability.irradiation]

- section: "5.4.4.2.4"
  heading: Scale factor stability
  clauses:
  - id: 5.4.4.2.4a
    title: Scale factor stability over a period
    summary: Scale factor variation over a stated period with its performance type, given the environment between the estimates.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.stability]

- section: "5.4.4.2.5"
  heading: Scale factor thermal sensitivity
  clauses:
  - id: 5.4.4.2.5a
    title: Scale factor change over the operating temperatures
    summary: Scale factor variation across the whole operating temperature range, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.thermal-sensitivity]
  - id: 5.4.4.2.5b
    title: Scale factor change over a sub-range of temperature
    summary: Variation over a stated temperature interval inside the operating range, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:scale-factor.thermal-sensitivity]
  - id: 5.4.4.2.5c
    title: Operating temperature range for the scale factor
    summary: The operating temperature range the scale factor figures refer to is given.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.temperature_range]

- section: "5.4.4.3"
  heading: Scale factor verification requirements
  clauses:
  - id: 5.4.4.3a
    title: Scale factor measured on a motion table
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.4.3b
    title: Both signs of rate in the test sequence
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.4.3c
    title: Bias and applied rate known in the estimate
    summary: The scale factor estimate allows for what is known of the bias and of the applied rate (orientation to the table axis and to Earth rotation); an alignment estimate may be needed first.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.4.3d
    title: External time reference for the estimate
    summary: The estimate is processed against a precise time reference outside the unit, usually from the facility.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.4.3e
    title: Gyro time tag not used for the estimate
    summary: Keeps the time tag error out of the scale factor budget.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.4.3f
    title: How the uncompensated scale factor is computed
    summary: Mean over T of the applied rate (Earth rate included) divided by the uncompensated rate output.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:scale-factor.uncompensated]
  - id: 5.4.4.3g
    title: How the compensated scale factor is computed
    summary: Mean over T of the applied rate (Earth rate included) divided by the compensated rate output; correct for bias unless it is ten times below the requirement.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:scale-factor.compensated]
  - id: 5.4.4.3h
    title: Whole input range covered
    summary: Scale factor error is measured across the full operational input range with fine enough steps, low rates included.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:scale-factor.non-linearity, metric:scale-factor.low-rate-non-linearity]
  - id: 5.4.4.3i
    title: Deadband verified with fine rate steps
    summary: Deadband range and performance are checked with enough input rate resolution and span.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:scale-factor.deadband]
  - id: 5.4.4.3j
    title: Procedure for switch-on scale factor repeatability
    summary: Estimate once stabilised after warm-up, switch off until stable, switch on again with the table still turning, and estimate again after start-up and warm-up.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:scale-factor.repeatability.switch-on]
  - id: 5.4.4.3k
    title: Procedure for scale factor repeatability over an environment
    summary: Estimate once stabilised, apply the environmental test with the on/off state specified, and estimate again once stabilised.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:scale-factor.repeatability.mechanical, metric:scale-factor.repeatability.thermal-vacuum, metric:scale-factor.repeatability.irradiation]
  - id: 5.4.4.3l
    title: Procedure for scale factor stability
    summary: Estimate at agreed intervals over the specified periods in a stabilised state and derive the stability from all estimates.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:scale-factor.stability]
  - id: 5.4.4.3m
    title: Scale factor sensitivity measured in a stable state
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:scale-factor.thermal-sensitivity]
  - id: 5.4.4.3n
    title: Calibration set-up accuracy verified first
    summary: No scale factor verification without first checking the measurement accuracy of the calibration set-up.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "5.4.5"
  heading: Misalignment

- section: "5.4.5.1"
  heading: General requirements
  clauses:
  - id: 5.4.5.1a
    title: Confidence level of the misalignment error
    summary: Every alignment requirement states the confidence level of its figure, its own or from the spec defaults.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:misalignment.*:confidence_level]
  - id: 5.4.5.1b
    title: Alignment errors as half-cone values
    summary: Every alignment figure, in the spec and in the evidence, is a half-cone angle (root sum square of the two projections).
    kind: general
    form: shall
    actor: both
  - id: 5.4.5.1c
    title: Statistical interpretation of the misalignment error
    summary: Temporal, ensemble or mixed, for every alignment figure.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:misalignment.*:statistical_interpretation]
  - id: 5.4.5.1d
    title: Misalignment verified by test
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "5.4.5.2"
  heading: Misalignment performance requirements

- section: "5.4.5.2.1"
  heading: Absolute/relative alignment error
  clauses:
  - id: 5.4.5.2.1a
    title: Absolute alignment error to the MRF
    summary: Angle between each sensing axis and its nominal direction in the mechanical reference frame, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.absolute]
  - id: 5.4.5.2.1b
    title: Relative alignment error between axes
    summary: Alignment error of the sensing axes with respect to one another.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.relative]

- section: "5.4.5.2.2"
  heading: Absolute/relative alignment knowledge
  clauses:
  - id: 5.4.5.2.2a
    title: Alignment knowledge to the MRF
    summary: How well the axis directions in the MRF are known, with its performance type, counting launch, zero gravity, outgassing, moisture release and thermo-elastic effects.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.knowledge.absolute]
  - id: 5.4.5.2.2b
    title: Alignment knowledge to the ARF at delivery
    summary: How well the axis directions relative to the alignment cube frame are known when the unit is delivered, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.knowledge.delivery]

- section: "5.4.5.2.3"
  heading: Alignment repeatability
  clauses:
  - id: 5.4.5.2.3a
    title: Absolute alignment repeatability over mechanical environment
    summary: Change of the axes relative to the MRF across the mechanical tests, whatever the off time.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.repeatability.absolute.mechanical]
  - id: 5.4.5.2.3b
    title: Absolute alignment repeatability over thermal vacuum
    summary: Change of the axes relative to the MRF across thermal vacuum cycling, whatever the off time.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.repeatability.absolute.thermal-vacuum]
  - id: 5.4.5.2.3c
    title: Relative alignment repeatability over mechanical environment
    summary: Change of the axes relative to one another across the mechanical tests, whatever the off time.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.repeatability.relative.mechanical]
  - id: 5.4.5.2.3d
    title: Relative alignment repeatability over thermal vacuum
    summary: Change of the axes relative to one another across thermal vacuum cycling, whatever the off time.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.repeatability.relative.thermal-vacuum]

- section: "5.4.5.2.4"
  heading: Alignment stability
  clauses:
  - id: 5.4.5.2.4a
    title: Absolute alignment stability over a period
    summary: Drift of the axes relative to the MRF over a period the customer sets, with its performance type and the environment between measurements.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.stability.absolute]
  - id: 5.4.5.2.4b
    title: Relative alignment stability over a period
    summary: Drift of the axes relative to one another over a period the customer sets, with its performance type and the environment between measurements.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.stability.relative]

- section: "5.4.5.2.5"
  heading: Alignment thermal sensitivity
  clauses:
  - id: 5.4.5.2.5a
    title: Absolute alignment change over the operating temperatures
    summary: Variation of the axes relative to the MRF across the whole operating temperature range, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.thermal-sensitivity.absolute]
  - id: 5.4.5.2.5b
    title: Relative alignment change over the operating temperatures
    summary: Variation of the axes relative to one another across the whole operating temperature range, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.thermal-sensitivity.relative]
  - id: 5.4.5.2.5c
    title: Absolute alignment change over a temperature sub-range
    summary: Variation relative to the MRF over a customer interval inside the operating range, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.thermal-sensitivity.absolute]
  - id: 5.4.5.2.5d
    title: Relative alignment change over a temperature sub-range
    summary: Variation between axes over a customer interval inside the operating range, with its performance type.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:misalignment.thermal-sensitivity.relative]
  - id: 5.4.5.2.5e
    title: Operating temperature ranges for alignment
    summary: The operating temperature ranges the alignment figures refer to are given.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [field:conditions.*.temperature_range]

- section: "5.4.5.3"
  heading: Misalignment performance verification requirements
  clauses:
  - id: 5.4.5.3a
    title: Alignment measured on a motion table
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.5.3b
    title: Bias, scale factor and applied rate known in the estimate
    summary: The alignment estimate allows for bias, scale factor and applied rate; placing the sensing axis across the table axis and turning whole revolutions is good practice.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.5.3c
    title: Procedure for alignment repeatability over an environment
    summary: Estimate the alignment once stabilised, apply the environmental test with the on/off state specified, and estimate it again once stabilised.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:misalignment.repeatability.*]
  - id: 5.4.5.3d
    title: Procedure for alignment stability
    summary: Estimate the alignment at agreed intervals over the specified periods in a stabilised state; the stability comes from all estimates.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:misalignment.stability.*]
  - id: 5.4.5.3e
    title: Alignment sensitivity measured in a stable state
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:misalignment.thermal-sensitivity.*]
  - id: 5.4.5.3f
    title: Calibration set-up accuracy verified before alignment
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "5.4.6"
  heading: Measurement datation and latency

- section: "5.4.6.1"
  heading: General requirements
  clauses:
  - id: 5.4.6.1a
    title: Confidence level of datation and latency
    summary: Every datation, synchronisation and latency requirement states the confidence level of its figure.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:datation.*:confidence_level, each:synchronisation.*:confidence_level, each:latency.*:confidence_level]
  - id: 5.4.6.1b
    title: Statistical interpretation of datation and latency
    summary: Temporal, ensemble or mixed, for every datation, synchronisation and latency figure.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:datation.*:statistical_interpretation, each:synchronisation.*:statistical_interpretation, each:latency.*:statistical_interpretation]

- section: "5.4.6.2"
  heading: Measurement datation and latency performance requirements

- section: "5.4.6.2.1"
  heading: Measurement Datation accuracy
  clauses:
  - id: 5.4.6.2.1a
    title: Time tag with the output data
    summary: The output carries the internal time at which the inertial measurement was taken.
    kind: functional
    form: shall
    actor: unit
    fulfilled_by: [field:timing.time_tag]
  - id: 5.4.6.2.1b
    title: Time tag quantisation
    summary: The smallest step of the time tag.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:datation.quantisation]
  - id: 5.4.6.2.1c
    title: Time tag scale factor error
    summary: May be given for several intervals and temperature ranges, each with its conditions.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:datation.scale-factor-error]
  - id: 5.4.6.2.1d
    title: Time tag jitter
    summary: Largest change of the dating error from one time tag to the next.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:datation.jitter]

- section: "5.4.6.2.2"
  heading: Synchronization performances
  clauses:
  - id: 5.4.6.2.2a
    title: Delay from synchronisation to measurement date
    summary: Time from the synchronisation command (on the bus or on a dedicated line) to the date of the axis measurements.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:synchronisation.delay]

- section: "5.4.6.2.3"
  heading: Latency
  clauses:
  - id: 5.4.6.2.3a
    title: Latency between data on the bus and the TM request
    summary: Time between a measurement being ready on the bus and the arrival of the telemetry request.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:latency.tm-request]
  - id: 5.4.6.2.3b
    title: Latency from measurement date to bus availability
    summary: Time from the date of a measurement to the moment it can be read on the bus.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:latency.availability]

- section: "5.4.6.3"
  heading: Measurement datation and latency verification requirements
  clauses:
  - id: 5.4.6.3a
    title: Datation and latency verified by analysis
    summary: A recommendation to verify datation and latency by analysis, the time tag scale factor apart.
    kind: verification
    form: should
    actor: supplier
    verification: [analysis]
    fulfilled_by: [metric:datation.quantisation, metric:datation.jitter, metric:synchronisation.delay, metric:latency.*]
  - id: 5.4.6.3b
    title: Time tag scale factor by test
    summary: A permission to characterise the time tag scale factor by test, following the time tag over a long period against an external time reference.
    kind: verification
    form: may
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:datation.scale-factor-error]

- section: "5.4.7"
  heading: Start-up performances

- section: "5.4.7.1"
  heading: General requirements
  clauses:
  - id: 5.4.7.1a
    title: Confidence level of the start-up performance
    summary: The start-up rate error figure states its confidence level.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:start-up.rate-error:confidence_level]
  - id: 5.4.7.1b
    title: Statistical interpretation of the start-up performance
    summary: Temporal, ensemble or mixed, for the start-up rate error.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:start-up.rate-error:statistical_interpretation]

- section: "5.4.7.2"
  heading: Start-up performance requirements
  clauses:
  - id: 5.4.7.2a
    title: Rate error at the end of start-up
    summary: Error of the rate, or of the increment over one sample interval, when start-up ends, given relative to the input rate together with a largest absolute error.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:start-up.rate-error]

- section: "5.4.7.3"
  heading: Start-up performance verification requirements
  clauses:
  - id: 5.4.7.3a
    title: Start-up performance tested over range and environment
    summary: Tested across the operational input range and the operational environment.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:start-up.rate-error]

- section: "5.4.8"
  heading: Warm-up phase performances

- section: "5.4.8.1"
  heading: General requirements
  clauses:
  - id: 5.4.8.1a
    title: Confidence level of the warm-up performance
    summary: The warm-up drift figure states its confidence level.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:warm-up.integrated-drift:confidence_level]
  - id: 5.4.8.1b
    title: Statistical interpretation of the warm-up performance
    summary: Temporal, ensemble or mixed, for the warm-up drift.
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [each:warm-up.integrated-drift:statistical_interpretation]

- section: "5.4.8.2"
  heading: Warm-up performance requirements
  clauses:
  - id: 5.4.8.2a
    title: Largest integrated drift during warm-up
    summary: The angle accumulated from drift during the whole warm-up stays under a customer maximum.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:warm-up.integrated-drift]
  - id: 5.4.8.2b
    title: Optional warm-up performance figures
    summary: The customer may add figures that hold during warm-up, for the error families 5.4.8.2b.1 to 5.4.8.2b.4 (requirements with phase warm-up).
    kind: performance
    form: may
    actor: customer
    fulfilled_by: [metric:bias.*, metric:noise.*, metric:scale-factor.*, metric:misalignment.*]
  - id: 5.4.8.2b.1
    title: Bias during warm-up
    summary: Bias figures of 5.4.2 that hold during warm-up.
    kind: performance
    form: may
    actor: customer
    fulfilled_by: [metric:bias.*]
  - id: 5.4.8.2b.2
    title: Noise during warm-up
    summary: Noise figures of 5.4.3 that hold during warm-up.
    kind: performance
    form: may
    actor: customer
    fulfilled_by: [metric:noise.*]
  - id: 5.4.8.2b.3
    title: Scale factor error during warm-up
    summary: Scale factor figures of 5.4.4 that hold during warm-up.
    kind: performance
    form: may
    actor: customer
    fulfilled_by: [metric:scale-factor.*]
  - id: 5.4.8.2b.4
    title: Misalignment during warm-up
    summary: Alignment figures of 5.4.5 that hold during warm-up.
    kind: performance
    form: may
    actor: customer
    fulfilled_by: [metric:misalignment.*]

- section: "5.4.8.3"
  heading: Warm-up performance verification requirements
  clauses:
  - id: 5.4.8.3a
    title: Warm-up performance verified by test
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:warm-up.integrated-drift]
  - id: 5.4.8.3b
    title: Warm-up tested in a stable environment
    summary: Unless the spec says otherwise, the environment is held stable during the warm-up test.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
  - id: 5.4.8.3c
    title: Warm-up figures verified like the steady ones
    summary: Warm-up figures for bias, noise, scale factor or alignment are verified with the methods the steady-state clauses prescribe for them (bias 5.4.2.3, noise 5.4.3.3, scale factor 5.4.4.3, alignment 5.4.5.3).
    kind: verification
    form: shall
    actor: supplier
    verification: [test]

- section: "5.4.9"
  heading: Measured output bandwidth

- section: "5.4.9.1"
  heading: Measured output bandwidth performance requirements
  clauses:
  - id: 5.4.9.1a
    title: Measured output bandwidth
    summary: The lowest bandwidth each output has to reach, as measured with sine inputs (5.4.9.2).
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:output.bandwidth]

- section: "5.4.9.2"
  heading: Measured output bandwidth Verification methods
  clauses:
  - id: 5.4.9.2a
    title: Bandwidth tested with sine inputs
    summary: Sinusoidal rates up to the frequency of the requirement are applied and the output is compared with the motion.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:output.bandwidth]

- section: "5.4.10"
  heading: Anti-aliasing filter

- section: "5.4.10.1"
  heading: General requirements
  clauses:
  - id: 5.4.10.1a
    title: Filter consistent with sampling and bandwidth
    summary: The anti-aliasing requirement agrees with the sampling frequency and with the output bandwidth asked (filter frequency below half the sampling frequency).
    kind: general
    form: shall
    actor: customer
    fulfilled_by: [field:anti_aliasing.filter_frequency, metric:anti-aliasing.template]

- section: "5.4.10.2"
  heading: Anti-aliasing performance requirements
  clauses:
  - id: 5.4.10.2a
    title: Anti-aliasing frequency template
    summary: The filter is given as a template of gain and phase against frequency.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:anti-aliasing.template]

- section: "5.4.10.3"
  heading: Anti-aliasing performance verification requirements
  clauses:
  - id: 5.4.10.3a
    title: Anti-aliasing verified by test
    summary: With stimuli, by comparing unfiltered and filtered data, or on the bench as for the bandwidth test.
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:anti-aliasing.template]

- section: "5.4.11"
  heading: Data quantisation

- section: "5.4.11.1"
  heading: Data quantisation performance requirements
  clauses:
  - id: 5.4.11.1a
    title: Data quantisation
    summary: Size of one output LSB; the register size fits range, frequency and quantisation, and the LSB fits the quantisation noise figure.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:output.quantisation]

- section: "5.4.11.2"
  heading: Data quantisation verification requirements
  clauses:
  - id: 5.4.11.2a
    title: Data quantisation verified by test
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:output.quantisation]

- section: "5.4.12"
  heading: Failure detection efficiency

- section: "5.4.12.1"
  heading: Failure detection performance requirements
  clauses:
  - id: 5.4.12.1a
    title: Failure detection coverage
    summary: Share of failures detected in measurement mode, as a percentage.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:failure-detection.coverage]
  - id: 5.4.12.1b
    title: Envelope of degraded performance
    summary: For failures that push performance beyond the specified values, the envelope of that degraded performance is stated.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:failure-detection.degraded-envelope]
  - id: 5.4.12.1c
    title: False alarm risk of failure detection
    summary: Chance of a false failure alarm in measurement mode, as a percentage.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:failure-detection.false-alarm]

- section: "5.4.12.2"
  heading: Failure detection verification requirements
  clauses:
  - id: 5.4.12.2a
    title: Failure detection verified by analysis
    summary: A recommendation to verify the failure detection figures by analysis.
    kind: verification
    form: should
    actor: supplier
    verification: [analysis]
    fulfilled_by: [metric:failure-detection.*]

- section: "5.4.13"
  heading: Stimulation

- section: "5.4.13.1"
  heading: Stimulation performance requirements
  clauses:
  - id: 5.4.13.1a
    title: Stimulation performance
    summary: The spec gives the performance of the stimulation function, for instance its resolution and its scale factor error.
    kind: performance
    form: shall
    actor: customer
    fulfilled_by: [metric:stimulation.resolution, metric:stimulation.scale-factor-error]

- section: "5.4.13.2"
  heading: Stimulation verification requirements
  clauses:
  - id: 5.4.13.2a
    title: Stimulation performance verified by test
    kind: verification
    form: shall
    actor: supplier
    verification: [test]
    fulfilled_by: [metric:stimulation.*]

- section: "5.5"
  heading: Functional and performance mathematical model
  clauses:
  - id: 5.5a
    title: FMM on customer request
    summary: The customer may ask the supplier for a time-domain functional and performance model of the gyro; the spec asks for it in a statement.
    kind: general
    form: may
    actor: customer
    fulfilled_by: [metric:statement]
  - id: 5.5b
    title: FMM follows the Annex A DRD
    kind: general
    form: shall
    actor: supplier
  - id: 5.5c
    title: FMM represents the real performance
    summary: For the specified motion profiles, the model reproduces how the actual sensor performs.
    kind: performance
    form: shall
    actor: supplier
  - id: 5.5d
    title: FMM takes environmental parameters
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5e
    title: FMM covers every specified error
    summary: Each performance error named in the requirements appears in the model.
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f
    title: Content of the FMM
    summary: The model contains at least the items 5.5f.1 to 5.5f.14; a state machine may represent transients such as warm-up.
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.1
    title: Stimuli
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.2
    title: Projection into the reference frames
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.3
    title: Measurement deadband
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.4
    title: Anti-aliasing filter
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.5
    title: Integration and sampling
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.6
    title: Datation error
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.7
    title: Delays
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.8
    title: Misalignment and scale factor error
    summary: With and without compensation.
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.9
    title: Bias
    summary: With and without compensation.
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.10
    title: Bias dependence on the environment
    summary: Including, where compensated, the effect of the error of the temperature measurement.
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.11
    title: Scale factor dependence on the environment
    summary: Including, where compensated, the effect of the error of the temperature measurement.
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.12
    title: Noise model
    summary: ARW, AWN, RRW, rate flicker and quantisation.
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.13
    title: Saturation
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5f.14
    title: Functional failures
    summary: Such as degraded performance or frozen outputs.
    kind: functional
    form: shall
    actor: supplier
  - id: 5.5g
    title: FMM parameters as single or nominal and worst-case values
    kind: general
    form: may
    actor: supplier
  - id: 5.5h
    title: Naming convention for FMM parameters
    summary: Parameters and variables of the model follow a defined naming convention.
    kind: general
    form: shall
    actor: supplier
  - id: 5.5i
    title: FMM fidelity validated
    summary: The model is shown to match the real time-domain behaviour of the sensor over the specified environment, with supplier-defined cases correlated with unit test results.
    kind: verification
    form: shall
    actor: supplier

- section: "A"
  heading: Functional and performance mathematical model (FMM) description - DRD

- section: "A.2"
  heading: Expected response

- section: "A.2.1"
  heading: Scope and content

- section: "A.2.1<1>"
  heading: Introduction
  clauses:
  - id: A.2.1<1>a
    title: Purpose and context of the FMM description
    summary: The document says why it was written, what it is for and what it holds.
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<1>b
    title: Open issues, assumptions and constraints
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<1>c
    title: Model status and limitations
    summary: A detailed account of how far the model goes and where it stops.
    kind: DRD
    form: shall
    actor: supplier

- section: "A.2.1<2>"
  heading: Applicable and reference documents
  clauses:
  - id: A.2.1<2>a
    title: Applicable and reference documents listed
    kind: DRD
    form: shall
    actor: supplier

- section: "A.2.1<3>"
  heading: Definitions and abbreviations
  clauses:
  - id: A.2.1<3>a
    title: Glossary and FMM-specific terms
    summary: Names the glossary that applies and explains the terms and abbreviations particular to the model.
    kind: DRD
    form: shall
    actor: supplier

- section: "A.2.1<4>"
  heading: Functional mathematical model (FMM)
  clauses:
  - id: A.2.1<4>a
    title: Signal chain from inertial rate to outputs
    summary: The document walks through each step from the true inertial angular rate to what the gyro outputs.
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<4>b
    title: Minimum FMM outputs
    summary: The model outputs at least the items A.2.1<4>b.1 and A.2.1<4>b.2.
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<4>b.1
    title: Measured rate and its time
    summary: The angular rate the gyro would deliver, with its date.
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<4>b.2
    title: Health status
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<4>c
    title: FMM outputs match the clause 4 outputs
    summary: The model gives the gyro outputs of clause 4 that the sensor actually has.
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<4>d
    title: FMM parameters documented
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<4>e
    title: Modelling constraints and implementation issues
    summary: States the limits of the modelling and the delicate points of implementing it, with their effect on performance.
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<4>f
    title: Expected outputs for given input profiles
    summary: Shows the time series the model is expected to produce for stated input profiles.
    kind: DRD
    form: shall
    actor: supplier

- section: "A.2.1<5>"
  heading: Software tools
  clauses:
  - id: A.2.1<5>a
    title: Development tools named
    summary: The document names the software tools used to build the model.
    kind: DRD
    form: shall
    actor: supplier

- section: "A.2.1<6>"
  heading: Files and lists
  clauses:
  - id: A.2.1<6>a
    title: Attachments to the FMM description
    summary: The items A.2.1<6>a.1 and A.2.1<6>a.2 come with the document.
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<6>a.1
    title: List of delivered files
    kind: DRD
    form: shall
    actor: supplier
  - id: A.2.1<6>a.2
    title: Source listings of the FMM
    summary: Listings of the model sources, in the form the tools used give them.
    kind: DRD
    form: shall
    actor: supplier
