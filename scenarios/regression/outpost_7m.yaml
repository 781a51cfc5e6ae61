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
#   hit_rate 0.91 0.86 0.76 0.86 0.86 of 23/22/21/22/22 shots (oracle 129/140 = 0.92)
#   aim_error_rms 18.6 19.1 18.9 18.8 19.3 mrad; track_pos_rms 43.6 44.4 48.4 43.4 59.7 mm
#   detect_recall 0.539-0.541; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.66"
  aim_error_rms_mrad: "<= 24.1"
  track_pos_rms_mm: "<= 74.7"
  detect_recall: ">= 0.48"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
