# Outpost (3 armors, fixed centre, 0.8*pi rad/s) at 7 m.
extends: ../base.yaml
name: outpost_7m
duration: 4.0
enemy:
  type: outpost
  number: 6
  position: [7.0, 0.0]
  spin: {kind: constant, rate: 2.5133}

# Expectations (inproc, spinning_robot), measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.96 1.00 1.00 0.96 0.96 of 25/27/27/26/26 shots (oracle 120/120 = 1.00)
#   aim_error_rms 16.5 17.4 16.7 17.5 17.1 mrad; track_pos_rms 42.0 46.3 40.6 43.2 54.7 mm
#   detect_recall 0.735-0.749; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.86"
  aim_error_rms_mrad: "<= 21.9"
  track_pos_rms_mm: "<= 68.4"
  detect_recall: ">= 0.68"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
