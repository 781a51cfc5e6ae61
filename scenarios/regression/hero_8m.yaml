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
#   hit_rate 1.00 1.00 0.96 0.96 1.00 of 23/23/23/24/24 shots (oracle 121/122 = 0.99)
#   aim_error_rms 25.0 25.6 25.8 25.5 26.6 mrad; track_pos_rms 24.0 24.1 28.3 23.4 30.1 mm
#   detect_recall 0.764-0.769; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.85"
  aim_error_rms_mrad: "<= 33.3"
  track_pos_rms_mm: "<= 37.6"
  detect_recall: ">= 0.71"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
