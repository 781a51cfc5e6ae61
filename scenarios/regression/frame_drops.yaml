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
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 17/18/15/16/17 shots
#   aim_error_rms 42.1 42.9 40.0 44.9 45.4 mrad; track_pos_rms 13.4 12.4 13.4 14.3 13.2 mm
#   detect_recall 0.725 0.725 0.730 0.725 0.735; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 56.8"
  track_pos_rms_mm: "<= 17.9"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
