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
#   hit_rate 0.92 1.00 0.96 0.91 1.00 of 24/24/23/22/22 shots (oracle 121/122 = 0.99)
#   aim_error_rms 25.9 25.3 25.6 26.0 27.2 mrad; track_pos_rms 24.7 27.4 23.8 23.0 31.9 mm
#   detect_recall 0.762-0.766; attitude_rms max 0.212 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.80"
  aim_error_rms_mrad: "<= 34.0"
  track_pos_rms_mm: "<= 39.9"
  detect_recall: ">= 0.71"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
