# An infantry 5.5 m away dodging and spinning about 7 rad/s beside a barrier that hides it
# when it dodges to its right, across a bump that tilts it: the 5-6 m budget case.
extends: ../match_plant.yaml
name: match_infantry_5m
duration: 6.0
enemy:
  position: [5.5, 0.0]
  spin: {kind: evasive, rate: 7, min_rate: 5, max_rate: 9, hold: 0.8, reverse_probability: 0.2}
  translation: {kind: evasive, speed: 1.5, amplitude: 0.8, hold: 0.8}
arena:
  obstacles:
    - {position: [4.7, 0.7], yaw: 0.0, size: [1.2, 0.1, 0.45]}  # hides it at y > ~0.1 m
  bumps:                               # a rough-road strip it dodges across (3 cm, estimate)
    - {position: [5.5, -0.3], yaw: 1.5708, length: 3.0, width: 0.3, height: 0.03}

# Expectations (inproc, spinning_robot), measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.64 0.40 0.60 0.53 0.64 of 22/20/20/17/22 shots (heat refuses 0-0 slots)
#   aim_error_rms 34.4 35.5 27.4 43.4 35.6 mrad; track_pos_rms 80.0 75.8 67.3 80.1 98.5 mm
#   detect_recall 0.697-0.747; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.30"
  aim_error_rms_mrad: "<= 54.3"
  track_pos_rms_mm: "<= 123.2"
  detect_recall: ">= 0.64"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
