# Hero (large armor) at 6 m, spinning slowly at 2 rad/s.
extends: ../base.yaml
name: hero_6m
duration: 3.0
enemy:
  type: hero
  number: 1                              # the hero carries "1" (base.yaml's "3" on large plates read as a 2-armor balance)
  position: [6.0, 0.0]
  spin: {kind: constant, rate: 2.0}

# Expectations (inproc, spinning_robot), measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 0.95 of 24/23/24/24/22 shots
#   aim_error_rms 13.8 15.3 15.6 15.5 15.6 mrad; track_pos_rms 21.6 10.2 13.4 7.0 6.9 mm
#   detect_recall 0.851-0.860; attitude_rms max 0.210 deg; clock_map_error max 86.6 us
#   (33ae0cb, before the plate size by class: hit_rate 0.82 0.79 0.94 0.80 0.72, track_pos_rms 441 mm worst)
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.85"
  aim_error_rms_mrad: "<= 19.6"
  track_pos_rms_mm: "<= 27.0"
  detect_recall: ">= 0.80"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
