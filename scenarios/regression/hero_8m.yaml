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
#   hit_rate 0.96 0.96 0.95 0.91 1.00 of 24/23/21/22/23 shots (oracle 121/122 = 0.99)
#   aim_error_rms 25.6 24.3 24.6 24.4 25.6 mrad; track_pos_rms 40.3 46.1 40.3 60.5 87.1 mm
#   detect_recall 0.830-0.841; attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.80"
  aim_error_rms_mrad: "<= 32.0"
  track_pos_rms_mm: "<= 109.0"
  detect_recall: ">= 0.77"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
