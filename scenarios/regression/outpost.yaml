# Outpost: 3 armors turning at 0.8*pi rad/s, 5 m away.
extends: ../base.yaml
name: outpost
duration: 4.0
enemy:
  type: outpost
  number: 6                              # the outpost icon (base.yaml's "3" made the classifier pick 4 armors)
  position: [5.0, 0.0]
  spin: {kind: constant, rate: 2.5133}   # 0.8*pi rad/s

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 25/25/25/24/25 shots
#   aim_error_rms 21.5 21.4 21.3 21.6 21.8 mrad; track_pos_rms 23.9 20.2 18.6 15.9 18.9 mm
#   detect_recall 0.750-0.756; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
#   (33ae0cb, before the outpost's body stopped hiding two plates' bars: 0.92 of 48 shots pooled)
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 27.3"
  track_pos_rms_mm: "<= 29.9"
  detect_recall: ">= 0.70"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
