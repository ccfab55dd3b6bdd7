# A digital 2nd-order Butterworth (bilinear transform) declared by its coefficients b/a at Fs,
# with the half-sample delay of an integrate-and-dump increment output.
# Check it with: ecssgyro aa-filter specs/filters/digital-butterworth.yaml
sampling_frequency: 1000 Hz
filter_frequency: 100 Hz
delay: 0.5 ms
filter:
  kind: digital
  b: [0.06973412721021735, 0.1394682544204347, 0.06973412721021735]
  a: [1.0, -1.1267595577101586, 0.40569606655102797]
