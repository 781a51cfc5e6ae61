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

# Expectations (inproc, spinning_robot), measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.90 0.93 0.93 0.97 0.97 of 29 shots each
#   aim_error_rms 42.4 39.9 39.1 42.2 43.9 mrad; track_pos_rms 6.9 7.2 10.8 7.5 10.8 mm
#   detect_recall 0.820-0.834; attitude_rms max 0.207 deg; clock_map_error max 86.6 us
#   (33ae0cb, before the plate size by class: hit_rate 0.61 0.62 0.59 0.64 0.54)
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.79"
  aim_error_rms_mrad: "<= 54.9"
  track_pos_rms_mm: "<= 13.5"
  detect_recall: ">= 0.76"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
