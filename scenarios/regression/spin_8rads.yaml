# Infantry spinning in place at a constant 8 rad/s, 5.0 m away.
extends: ../base.yaml
name: spin_8rads
duration: 3.0
enemy:
  position: [5.0, 0.0]
  spin: {kind: constant, rate: 8.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.93 1.00 1.00 0.93 1.00 of 15/15/14/14/14 shots
#   aim_error_rms 28.4 28.7 28.5 28.7 28.4 mrad; track_pos_rms 42.2 42.3 40.6 42.2 43.4 mm
#   detect_recall 0.712 0.709 0.712 0.707 0.705; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.82"
  aim_error_rms_mrad: "<= 35.9"
  track_pos_rms_mm: "<= 54.4"
  detect_recall: ">= 0.65"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
