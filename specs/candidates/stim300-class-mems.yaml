# yaml-language-server: $schema=../../schemas/candidate.schema.json
#
# Candidate B for `ecssgyro compare`: a three-axis MEMS rate sensor of the class of the Safran
# Sensonor STIM300, in the data sheet structure of Annex B. An example, not a supplier document.
#
# Where the figures come from: the values are the public STIM300 figures collected in
# ../../../shared/DESIGN.md ("STIM300 MEMS ARW 0.15 deg/sqrt(h), bias instability 0.5 deg/h,
# SF 500 ppm, non-linearity 25-50 ppm, misalignment 1 mrad"); the non-linearity is the upper
# end of that span. The header is the example product of specs/mems-leo-smallsat.yaml. The
# public figures say neither performance type nor life: this example sheet declares them
# (max, at EOL over 5 years, the product's design life). The input range of the non-linearity
# is not in the public figures and is left out.
ecssgyro_datasheet: 1
source: >-
  ecssgyro example sheet from the public STIM300 figures of DESIGN.md (vendor or secondary
  sources); performance type and life declared by the example
product:
  name: STIM300-class MEMS rate sensor unit (example)
  supplier: Example MEMS Supplier
  configuration: Multiple-axis, three MEMS gyros with independent sense electronics
  interface: RS-422, 921.6 kbit/s datagrams
  power: 1.5 W
  voltage: 5 V
  voltage_range: [4.5 V, 5.5 V]
  output_frequency: 125 Hz
  operating_temperature: [-40 degC, 85 degC]
  mass: 55 g
  dimensions: {width: 45 mm, depth: 39 mm, height: 22 mm}
  lifetime: 5 year
  flight_experience: Commercial unit flown on several LEO small satellites
  environments_tested:
    - Thermal cycling, -40 degC to +85 degC
    - Random vibration 14 gRMS per axis, 2 min
  failure_detection: Status byte per datagram with per-axis range and self-test flags
  synchronisation: External trigger input or free-running at the output frequency
  stimulation: None; tested with applied rates only
  axes_dependency: Axes are independent but share the power supply and the serial link
performances:
  life: EOL
  lifetime: 5 year
  description: 5 years in LEO
  temperature: worst case over the operating range
figures:
  - metric: noise.arw
    value: 0.15 deg/sqrt(h)
    performance_type: max
    source: "DESIGN.md: STIM300 MEMS ARW 0.15 deg/sqrt(h)"
  - metric: noise.bias-instability
    value: 0.5 deg/h
    performance_type: max
    source: "DESIGN.md: STIM300 MEMS bias instability 0.5 deg/h"
  - metric: scale-factor.compensated
    value: 500 ppm
    performance_type: max
    nominal: 1
    source: "DESIGN.md: STIM300 MEMS SF 500 ppm"
    note: Read as the accuracy of the compensated scale factor of a rate output (nominal 1).
  - metric: scale-factor.non-linearity
    value: 50 ppm
    performance_type: max
    source: "DESIGN.md: STIM300 MEMS non-linearity 25-50 ppm (upper end)"
  - metric: misalignment.absolute
    value: 1 mrad
    performance_type: max
    source: "DESIGN.md: STIM300 MEMS misalignment 1 mrad"
