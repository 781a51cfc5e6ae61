# Outpost (3 armors, fixed centre, 0.8*pi rad/s) at 7 m.
extends: ../base.yaml
name: outpost_7m
duration: 4.0
enemy:
  type: outpost
  number: 6
  position: [7.0, 0.0]
  spin: {kind: constant, rate: 2.5133}

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 0.95 1.00 1.00 of 20/21/19/21/16 shots (oracle 120/120 = 1.00)
#   aim_error_rms 18.8 18.3 18.6 18.3 18.4 mrad; track_pos_rms 50.4 52.0 46.4 56.8 43.8 mm
#   detect_recall 0.538-0.541; attitude_rms max 0.207 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.84"
  aim_error_rms_mrad: "<= 23.6"
  track_pos_rms_mm: "<= 71.1"
  detect_recall: ">= 0.48"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
