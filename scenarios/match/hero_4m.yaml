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

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.61 0.62 0.59 0.64 0.54 of 28/29/29/28/28 shots (heat refuses 1-15 slots)
#   aim_error_rms 78.4 76.1 69.1 52.7 71.9 mrad; track_pos_rms 268.2 262.6 296.3 268.2 269.6 mm
#   detect_recall 0.779-0.799; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.43"
  aim_error_rms_mrad: "<= 98.1"
  track_pos_rms_mm: "<= 370.4"
  detect_recall: ">= 0.72"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
