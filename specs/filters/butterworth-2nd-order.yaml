# A 2nd-order analog Butterworth with its cut-off 2 % above Fr: passes the 5.4.10.2 example.
# Check it with: ecssgyro aa-filter specs/filters/butterworth-2nd-order.yaml
sampling_frequency: 1000 Hz
filter_frequency: 100 Hz
filter:
  kind: butterworth
  order: 2
  cutoff: 102 Hz
