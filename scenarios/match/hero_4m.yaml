# A hero (large plates, number 1) 4 m away spinning at a random 2-6 rad/s and strafing:
# another robot type and another motion style than the evasive infantry.
extends: ../match_plant.yaml
name: match_hero_4m
duration: 6.0
enemy:
  type: hero
  number: 1
  position: [4.0, 0.0]
  spin: {kind: random, min_rate: 2, max_rate: 6, hold: 0.8}
  translation: {kind: strafe, axis: [0, 1], amplitude: 0.5, period: 3.0}

# Expectations (inproc, spinning_robot), measured 2026-12-18, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.90 0.93 0.93 1.00 0.97 of 29 shots each
#   aim_error_rms 42.5 39.7 39.1 42.0 43.8 mrad; track_pos_rms 6.7 7.4 11.3 8.0 10.8 mm
#   detect_recall 0.819-0.827; attitude_rms max 0.207 deg; clock_map_error max 86.6 us
#   (33ae0cb, before the plate size by class: hit_rate 0.61 0.62 0.59 0.64 0.54)
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.79"
  aim_error_rms_mrad: "<= 54.8"
  track_pos_rms_mm: "<= 14.2"
  detect_recall: ">= 0.76"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
