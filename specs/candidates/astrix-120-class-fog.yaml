# yaml-language-server: $schema=../../schemas/candidate.schema.json
#
# Candidate A for `ecssgyro compare`: a three-axis FOG of the class of the Airbus Defence and
# Space Astrix 120, as its supplier would answer the GEO spec (specs/fog-geo-3axis.yaml) in the
# data sheet structure of Annex B. An example, not a supplier document.
#
# Where the figures come from: the values are the public Astrix 120 figures collected in
# ../../../shared/DESIGN.md ("Real units for example specs (vendor or secondary sources):
# Astrix 120 FOG ARW 0.002 deg/sqrt(h), bias 0.01 deg/h, SF 100 ppm"); the header is the
# example product of specs/fog-geo-3axis.yaml. The public figures say neither their performance
# type nor their life: this example sheet declares them (max, at EOL over 18 years, the
# product's design life), as a supplier's sheet has to. What the public figures do not state
# (the period of the bias figure) is left out, and the comparison says "unknown" for it.
ecssgyro_datasheet: 1
source: >-
  ecssgyro example sheet from the public Astrix 120 figures of DESIGN.md (vendor or secondary
  sources); performance type and life declared by the example
product:
  name: Astrix 120-class three-axis FOG (example)
  supplier: Example Gyro Supplier
  configuration: Multiple-axis, three fibre-optic coils sharing one light source and one electronics
  interface: RS-422 asynchronous link, 115.2 kbit/s, plus a synchronisation pulse input
  power: 10 W
  voltage: 28 V
  voltage_range: [22 V, 37 V]
  output_frequency: 50 Hz
  operating_temperature: [-20 degC, 60 degC]
  mass: 4.9 kg
  dimensions: {width: 250 mm, depth: 180 mm, height: 130 mm}
  lifetime: 18 year
  flight_experience: Units of this class fly on GEO telecommunication and science platforms
  environments_tested:
    - Thermal vacuum cycling, -30 degC to +70 degC, 8 cycles
    - Random vibration 20 gRMS per axis, 2 min
  failure_detection: Built-in test of light source power and loop closure; a health word per axis
  synchronisation: Synchronous on the external pulse or on a bus command, else free-running
  stimulation: Electrical stimulation of each channel through the test connector
  axes_dependency: The three axes share the light source, so its failure takes out all three
performances:
  life: EOL
  lifetime: 18 year
  description: 18 years in GEO
  temperature: worst case over the operating range
figures:
  - metric: noise.arw
    value: 0.002 deg/sqrt(h)
    performance_type: max
    source: "DESIGN.md: Astrix 120 FOG ARW 0.002 deg/sqrt(h)"
  - metric: bias.stability
    value: 0.01 deg/h
    performance_type: max
    source: "DESIGN.md: Astrix 120 FOG bias 0.01 deg/h"
    note: The public figure names no period or observation time, so none is given here.
  - metric: scale-factor.compensated
    value: 100 ppm
    performance_type: max
    nominal: 1
    source: "DESIGN.md: Astrix 120 FOG SF 100 ppm"
    note: >-
      Read as the accuracy of the compensated scale factor of a rate output (nominal 1); the
      public figure does not say whether it is an accuracy or a stability.
