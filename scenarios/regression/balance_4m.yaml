# Balance infantry (2 large armors) spinning 6 rad/s at 4 m: the classifier's class and the
# large plates pick the 2-armor model.
extends: ../base.yaml
name: balance_4m
duration: 3.0
enemy:
  type: balance
  number: 4
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 6.0}

# Expectations (inproc, spinning_robot), measured 2026-12-18, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 10 shots each (oracle 70/70 = 1.00)
#   aim_error_rms 44.1 45.0 45.1 44.9 44.5 mrad; track_pos_rms 19.2 19.9 20.9 12.4 14.4 mm
#   detect_recall 0.825-0.832; attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.90"
  shots: ">= 5"
  aim_error_rms_mrad: "<= 56.5"
  track_pos_rms_mm: "<= 26.1"
  detect_recall: ">= 0.77"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
