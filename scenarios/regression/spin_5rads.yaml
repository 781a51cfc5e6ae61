# Infantry spinning in place at a constant 5 rad/s, 4.0 m away.
extends: ../base.yaml
name: spin_5rads
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 18/18/18/18/17 shots
#   aim_error_rms 41.8 44.6 42.0 43.2 44.8 mrad; track_pos_rms 12.9 13.5 12.8 13.5 12.5 mm
#   detect_recall 0.724 0.728 0.726 0.724 0.724; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 56.1"
  track_pos_rms_mm: "<= 16.9"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
