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
#   hit_rate 0.92 1.00 1.00 0.91 1.00 of 24/24/25/22/24 shots (oracle 121/122 = 0.99)
#   aim_error_rms 25.7 25.2 26.1 25.6 27.0 mrad; track_pos_rms 27.5 24.9 23.4 25.3 27.8 mm
#   detect_recall 0.762-0.767; attitude_rms max 0.212 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.80"
  aim_error_rms_mrad: "<= 33.8"
  track_pos_rms_mm: "<= 34.8"
  detect_recall: ">= 0.71"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
