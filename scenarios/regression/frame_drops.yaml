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
#   hit_rate 1.00 1.00 1.00 0.94 1.00 of 18 shots each
#   aim_error_rms 36.8 36.6 38.5 41.8 40.9 mrad; track_pos_rms 27.9 27.1 25.5 26.4 28.3 mm
#   detect_recall 0.723 0.723 0.730 0.725 0.733; detect_precision 1.000-1.000
#   attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.84"
  aim_error_rms_mrad: "<= 52.3"
  track_pos_rms_mm: "<= 35.4"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
