# Hero (4 large armors) at 8 m spinning 3 rad/s: pose at range.
extends: ../base.yaml
name: hero_8m
duration: 3.0
enemy:
  type: hero
  number: 1
  position: [8.0, 0.0]
  spin: {kind: constant, rate: 3.0}

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.96 1.00 0.96 1.00 1.00 of 25/25/23/23/24 shots (oracle 121/122 = 0.99)
#   aim_error_rms 25.1 25.3 25.4 24.4 24.9 mrad; track_pos_rms 39.7 33.9 36.6 51.9 38.7 mm
#   detect_recall 0.828-0.836; attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.85"
  aim_error_rms_mrad: "<= 31.8"
  track_pos_rms_mm: "<= 64.9"
  detect_recall: ">= 0.77"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
