# 10 % of camera frames dropped (seeded); infantry at 4 m spinning at 5 rad/s.
extends: ../base.yaml
name: frame_drops
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
camera:
  drop_rate: 0.1

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 18/17/16/15/17 shots
#   aim_error_rms 40.7 42.3 40.1 41.9 42.0 mrad; track_pos_rms 19.6 19.3 19.3 19.3 19.3 mm
#   detect_recall 0.713 0.713 0.715 0.717 0.713; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 52.9"
  track_pos_rms_mm: "<= 24.5"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
