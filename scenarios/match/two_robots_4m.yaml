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

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.93 0.93 0.83 0.96 0.96 of 29/28/29/28/28 shots (heat refuses 6-13 slots)
#   aim_error_rms 40.3 43.4 39.2 45.9 37.1 mrad; track_pos_rms 23.1 25.8 23.0 22.8 27.3 mm
#   detect_recall 0.712-0.729; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
#   target_switches 0 0 0 0 0; hits_second_enemy 0 0 0 0 0
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.72"
  aim_error_rms_mrad: "<= 57.4"
  track_pos_rms_mm: "<= 34.2"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
  shots_refused_heat: ">= 3"
