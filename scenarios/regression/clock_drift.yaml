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
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 36/35/35/35/37 shots
#   aim_error_rms 40.1 43.1 41.0 42.4 41.8 mrad; track_pos_rms 11.5 11.0 9.1 10.1 9.2 mm
#   detect_recall 0.722 0.725 0.724 0.727 0.723; detect_precision 1.000-1.000
#   attitude_rms max 0.208 deg; clock_map_error max 422.5 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 53.9"
  track_pos_rms_mm: "<= 14.4"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 634"
