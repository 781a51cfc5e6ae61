# An infantry 2 m away dodging and spinning about 7 rad/s (5-9, reversing now and then):
# issue 13's first budget case, set beside TongjiSuperPower's ~8 s to kill at 7 rad/s.
extends: ../match_plant.yaml
name: match_spin7_2m
duration: 6.0
enemy:
  position: [2.0, 0.0]
  spin: {kind: evasive, rate: 7, min_rate: 5, max_rate: 9, hold: 0.8, reverse_probability: 0.2}
  translation: {kind: evasive, speed: 1.5, amplitude: 0.5, hold: 0.8}

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.97 0.96 0.96 0.97 0.97 of 29/28/28/29/29 shots (heat refuses 5-11 slots)
#   aim_error_rms 96.4 86.4 92.7 91.0 90.6 mrad; track_pos_rms 13.2 17.1 13.1 13.1 14.2 mm
#   detect_recall 0.699-0.712; attitude_rms max 0.211 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.86"
  aim_error_rms_mrad: "<= 120.6"
  track_pos_rms_mm: "<= 21.4"
  detect_recall: ">= 0.64"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
  shots_refused_heat: ">= 2"
