# Infantry spinning in place at a constant 5 rad/s, 4.0 m away.
extends: ../base.yaml
name: spin_5rads
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 0.84 0.95 1.00 of 18/18/19/20/16 shots
#   aim_error_rms 47.7 48.8 34.8 50.1 79.2 mrad; track_pos_rms 87.8 83.5 87.9 89.7 110.7 mm
#   detect_recall 0.724 0.728 0.726 0.724 0.696; detect_precision 1.000-1.000
#   attitude_rms max 0.211 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.74"
  aim_error_rms_mrad: "<= 99.1"
  track_pos_rms_mm: "<= 138.5"
  detect_recall: ">= 0.64"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
