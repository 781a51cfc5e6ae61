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
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 24/24/24/22/23 shots
#   aim_error_rms 21.9 21.9 22.0 21.8 21.4 mrad; track_pos_rms 67.2 66.5 65.6 68.9 62.2 mm
#   detect_recall 0.655-0.657; attitude_rms max 0.207 deg; clock_map_error max 86.6 us
#   (33ae0cb, before the outpost's body stopped hiding two plates' bars: 0.92 of 48 shots pooled)
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 27.6"
  track_pos_rms_mm: "<= 86.2"
  detect_recall: ">= 0.60"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
