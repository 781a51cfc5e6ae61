# Two enemy infantry: the first 4 m away dodging and spinning about 7 rad/s, the second
# 1.5 m behind it and to our left, spinning too. Target selection matters: the tracker must
# keep to one robot while plates of both pass through its view.
extends: ../match_plant.yaml
name: match_two_robots_4m
duration: 6.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: evasive, rate: 7, min_rate: 5, max_rate: 9, hold: 0.8, reverse_probability: 0.2}
  translation: {kind: evasive, speed: 1.5, amplitude: 0.5, hold: 0.8}
second_enemy:
  enabled: true
  number: 4
  position: [5.5, 1.2]
  spin: {kind: evasive, rate: 6, min_rate: 4, max_rate: 8, hold: 0.8, reverse_probability: 0.2}
  translation: {kind: evasive, speed: 1.0, amplitude: 0.4, hold: 0.8}

# Expectations (inproc, spinning_robot), measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.93 0.96 0.90 0.97 1.00 of 29/28/29/29/28 shots (heat refuses 2-9 slots)
#   aim_error_rms 40.6 44.1 39.2 45.9 35.2 mrad; track_pos_rms 12.5 13.4 13.3 14.0 15.1 mm
#   detect_recall 0.721-0.732; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
#   target_switches 0 0 0 0 0; hits_second_enemy 0 0 0 0 0
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.79"
  aim_error_rms_mrad: "<= 57.4"
  track_pos_rms_mm: "<= 18.9"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
  shots_refused_heat: ">= 1"
