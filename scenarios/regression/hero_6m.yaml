# Hero (large armor) at 6 m, spinning slowly at 2 rad/s.
extends: ../base.yaml
name: hero_6m
duration: 3.0
enemy:
  type: hero
  number: 1                              # the hero carries "1" (base.yaml's "3" on large plates read as a 2-armor balance)
  position: [6.0, 0.0]
  spin: {kind: constant, rate: 2.0}

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 0.96 1.00 of 23/23/23/23/23 shots
#   aim_error_rms 16.7 15.0 16.0 14.0 15.7 mrad; track_pos_rms 17.7 15.2 12.2 25.6 17.9 mm
#   detect_recall 0.824-0.829; attitude_rms max 0.212 deg; clock_map_error max 86.6 us
#   (before the plate size by class: hit_rate 0.62-0.82, track_pos_rms 351-468 mm)
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.85"
  aim_error_rms_mrad: "<= 21.0"
  track_pos_rms_mm: "<= 32.1"
  detect_recall: ">= 0.77"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
