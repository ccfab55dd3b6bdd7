# Terms of ECSS-E-ST-60-21C clause 3.2 and abbreviations of clause 3.3. Ids, terms and
# abbreviations are facts of the standard; every definition here is written in our own words.

terms:
- id: 3.2.1
  term: alignment reference frame
  abbreviation: ARF
  definition: Right-handed frame tied to the optical cube of the gyro, its axes set by the normals of the cube faces; used to align the unit at integration.
- id: 3.2.2
  term: angle quantisation error
  definition: Noise caused by the discrete internal processing and the digital output of the gyro; on Allan and PSD plots it behaves like angular white noise.
- id: 3.2.3
  term: angular increment
  definition: The rotation accumulated from one output (or user request) to the next.
- id: 3.2.4
  term: angular random walk
  abbreviation: ARW
  definition: White noise on the rate output; slope -1/2 on a log-log Allan deviation plot (-1 on the Allan variance) and flat on the rate PSD.
- id: 3.2.5
  term: angular rate
  definition: How fast the angular position of a rotating body changes with time.
- id: 3.2.6
  term: angular white noise
  abbreviation: AWN
  definition: White noise on the angle; slope -1 on a log-log Allan deviation plot (-2 on the Allan variance) and +2 on the rate PSD.
- id: 3.2.7
  term: anti-aliasing filter
  definition: Filter inside the gyro that keeps fast spacecraft motion from folding into the sampled output.
- id: 3.2.8
  term: bias
  definition: The deterministic part of the measurement error that does not depend on the input rate, taken as the mean rate error over a stated time.
- id: 3.2.9
  term: bias instability
  definition: Low-frequency (flicker, pink) rate noise; flat on a log-log Allan deviation plot and slope -1 on the rate PSD.
- id: 3.2.10
  term: calibration
  definition: The tests and activities that characterise the deterministic errors of the gyro and, where useful, yield the parameters that compensate them.
- id: 3.2.11
  term: configuration status
  definition: Telemetry word reporting the current values of the adjustable settings of the gyro; its content is usually set by the supplier.
- id: 3.2.12
  term: cumulated angular increments
  definition: Running sum of the angular increments; it gives the total rotation rather than the rotation since the last request, survives lost transmissions, and its overflow is handled by the user.
- id: 3.2.13
  term: deadband
  definition: Range of input rotation within which the output moves by less than a stated fraction of the applied change.
- id: 3.2.14
  term: frequency bandwidth
  definition: The band of frequencies in which the sensor can measure the signal.
- id: 3.2.15
  term: frozen outputs
  definition: A fault in which the output keeps the same value over several acquisitions while the input changes.
- id: 3.2.16
  term: health status
  definition: Telemetry word with the results of the internal monitoring of the gyro, whose parameters the supplier defines.
- id: 3.2.17
  term: input axis misalignment
  definition: Angle between the actual sensing axis and the nominal sensing axis of the gyro.
- id: 3.2.18
  term: input range
  definition: The span of input values over which the unit meets its specified performance.
- id: 3.2.19
  term: mechanical reference frame
  abbreviation: MRF
  definition: Frame fixed to the mounting interface of the gyro, usually with Z normal to the mounting plane and X, Y in it; each unit of a multi-unit gyro has its own.
- id: 3.2.20
  term: multiple-axis configuration
  definition: A gyro with several sensing axes pointing in different directions on one structure, their directions given in the MRF or the ARF.
- id: 3.2.21
  term: noise
  definition: Errors of high frequency or short duration; during a noise measurement the channel temperature is taken as constant within a stated band.
- id: 3.2.22
  term: rate random walk
  abbreviation: RRW
  definition: White noise on the angular acceleration; slope +1/2 on a log-log Allan deviation plot (+1 on the Allan variance) and -2 on the rate PSD.
- id: 3.2.23
  term: repeatability
  definition: How closely results agree when taken in different periods of operation, for example across power cycles or environmental exposures, under otherwise equal conditions.
- id: 3.2.24
  term: scale factor error
  definition: The deterministic part of the measurement error that depends on the rate applied about the input axis.
- id: 3.2.25
  term: scale factor non linearity
  definition: Departure of the output from a reference scale factor across an input range, found for example by a least-squares straight-line fit.
- id: 3.2.26
  term: scale factor non linearity error
  definition: What is left of the non-linearity once it has been compensated.
- id: 3.2.27
  term: sensing reference frame
  abbreviation: SRF
  definition: The frame in which the axis outputs are given; for a single axis the sensing axis is its Z axis, and misalignment is the half-cone angle of the true axis off that Z.
- id: 3.2.28
  term: sensitivity
  definition: The change caused by one environmental change, such as temperature, all else held constant and the channel operating throughout.
- id: 3.2.29
  term: single-axis configuration
  definition: A gyro with one sensing axis.
- id: 3.2.30
  term: stability
  definition: Variation over a stated period during which the channel runs continuously under given operating conditions.
- id: 3.2.31
  term: start-up phase
  definition: Time from switch-on until the gyro first gives a valid output that meets its performance requirements.
- id: 3.2.32
  term: stimulation
  definition: A ground-test function for injecting a simulated angular motion profile into the gyro.
- id: 3.2.33
  term: validity flag
  definition: Flag telling whether a measurement output can be used.
- id: 3.2.34
  term: warm-up duration
  definition: Time from switch-on until the full nominal performance is reached.

abbreviations:
- {abbreviation: ARF, meaning: alignment reference frame}
- {abbreviation: ARW, meaning: angular random walk}
- {abbreviation: AWN, meaning: angular white noise}
- {abbreviation: BOL, meaning: beginning-of-life}
- {abbreviation: DRD, meaning: document requirements definition}
- {abbreviation: EGSE, meaning: electrical ground support equipment}
- {abbreviation: EOL, meaning: end-of-life}
- {abbreviation: FMM, meaning: functional mathematical model}
- {abbreviation: HK, meaning: housekeeping}
- {abbreviation: MRF, meaning: mechanical reference frame}
- {abbreviation: PPM, meaning: parts per million (1e-6)}
- {abbreviation: PSD, meaning: power spectral density}
- {abbreviation: RHR, meaning: right hand rule}
- {abbreviation: RRW, meaning: rate random walk}
- {abbreviation: SEE, meaning: single event effect}
- {abbreviation: SRF, meaning: sensing reference frame}
- {abbreviation: TM, meaning: telemetry}
- {abbreviation: w.r.t., meaning: with respect to}
