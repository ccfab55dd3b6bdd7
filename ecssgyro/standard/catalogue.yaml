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
#   customer_specifies  the spec must say something for this clause (else "to be specified").
#                       Defaults to true for a customer clause in the shall form and to false
#                       otherwise; set explicitly where a unit, supplier or joint clause leaves a
#                       value for the customer to give (4.3.1a: the start-up duration).
# Entries sit under their section; an entry's section must be the one its id names.
# Numbered steps of a measurement procedure (5.4.2.3.2d to f, 5.4.4.3j to l, 5.4.5.3c and d)
# belong to their lettered clause and have no entries of their own.

standard:
  id: ECSS-E-ST-60-21C
  title: Gyro terminology and performance specification
  date: 2017-02-15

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
    fulfilled_by: [metric:synchronisation.delay, metric:datation.jitter]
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
    kind: verification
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
    fulfilled_by: [metric:output.bandwidth]
  - id: 4.9.1d.2
    title: Bandwidth of the increment output
    summary: Angular increment output, raw or filtered.
    kind: functional
    form: shall
    actor: customer
    fulfilled_by: [metric:output.bandwidth]
  - id: 4.9.1d.3
    title: Bandwidth of the cumulated increment output
    summary: Cumulated angular increment output, unfiltered.
    kind: functional
    form: shall
    actor: customer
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
