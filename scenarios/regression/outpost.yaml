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
#   hit_rate 0.89 0.89 0.89 0.89 0.96 of 27/27/27/28/25 shots
#   aim_error_rms 22.2 22.1 22.1 22.1 22.1 mrad; track_pos_rms 56.9 56.4 56.4 56.4 57.3 mm
#   detect_recall 0.655-0.658; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
#   (before the outpost's body stopped hiding two plates' bars: 0.50-1.00 of 6-10 shots)
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.78"
  aim_error_rms_mrad: "<= 27.9"
  track_pos_rms_mm: "<= 71.7"
  detect_recall: ">= 0.60"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
