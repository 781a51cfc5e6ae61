# An infantry 2 m away dodging and spinning about 7 rad/s (5-9, reversing now and then):
# issue 13's first budget case, set beside TongjiSuperPower's ~8 s to kill at 7 rad/s.
extends: ../match_plant.yaml
name: match_spin7_2m
duration: 6.0
enemy:
  position: [2.0, 0.0]
  spin: {kind: evasive, rate: 7, min_rate: 5, max_rate: 9, hold: 0.8, reverse_probability: 0.2}
  translation: {kind: evasive, speed: 1.5, amplitude: 0.5, hold: 0.8}

# Expectations (inproc, spinning_robot), measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 29/28/28/29/28 shots (heat refuses 2-10 slots)
#   aim_error_rms 95.3 86.7 91.2 90.4 88.7 mrad; track_pos_rms 6.0 5.0 7.9 5.6 7.8 mm
#   detect_recall 0.706-0.721; attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 119.2"
  track_pos_rms_mm: "<= 9.9"
  detect_recall: ">= 0.65"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
  shots_refused_heat: ">= 2"
