# The PC's clock runs 123 s ahead of the MCU's and 150 ppm slow against it, over a jittery
# USB serial link (0.5 ms half-normal per sync message): the tracker must find the mapping
# from its sync exchanges alone. Infantry at 4 m spinning at 5 rad/s, 6 s so that the drift
# fit (after 2 s of exchanges) takes over.
extends: ../base.yaml
name: clock_drift
duration: 6.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
host_clock:
  offset_ms: 123456.789
  drift_ppm: -150.0
link:
  serial_jitter_ms: 0.5

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 37/36/37/37/37 shots
#   aim_error_rms 40.9 43.6 40.6 42.4 43.8 mrad; track_pos_rms 11.7 11.2 10.6 10.2 8.9 mm
#   detect_recall 0.723 0.723 0.722 0.723 0.723; detect_precision 1.000-1.000
#   attitude_rms max 0.208 deg; clock_map_error max 422.5 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 54.8"
  track_pos_rms_mm: "<= 14.6"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 634"
