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
# Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 0.94 0.83 0.95 0.94 of 18/17/18/19/18 shots
#   aim_error_rms 48.1 53.6 29.1 49.6 51.5 mrad; track_pos_rms 86.2 91.0 87.2 85.5 85.9 mm
#   detect_recall 0.723 0.719 0.730 0.727 0.735; detect_precision 1.000-1.000
#   attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.73"
  aim_error_rms_mrad: "<= 67.0"
  track_pos_rms_mm: "<= 113.8"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
