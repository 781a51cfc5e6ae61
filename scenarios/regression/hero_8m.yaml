# Hero (4 large armors) at 8 m spinning 3 rad/s: pose at range.
extends: ../base.yaml
name: hero_8m
duration: 3.0
enemy:
  type: hero
  number: 1
  position: [8.0, 0.0]
  spin: {kind: constant, rate: 3.0}

# Expectations (inproc, spinning_robot), measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.96 1.00 0.96 0.96 1.00 of 24/25/25/24/24 shots (oracle 121/122 = 0.99)
#   aim_error_rms 25.6 25.2 26.3 23.7 24.0 mrad; track_pos_rms 49.9 43.8 37.5 44.1 38.5 mm
#   detect_recall 0.833-0.847; attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.85"
  aim_error_rms_mrad: "<= 32.9"
  track_pos_rms_mm: "<= 62.5"
  detect_recall: ">= 0.78"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
