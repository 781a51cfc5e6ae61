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

# Expectations (inproc, spinning_robot), measured 2026-12-18, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.93 0.96 0.90 0.93 0.96 of 29/28/29/29/28 shots (heat refuses 2-10 slots)
#   aim_error_rms 41.0 44.8 39.5 45.3 35.6 mrad; track_pos_rms 12.8 12.9 12.8 13.5 15.2 mm
#   detect_recall 0.720-0.732; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
#   target_switches 0 0 0 0 0; hits_second_enemy 0 0 0 0 0
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.79"
  aim_error_rms_mrad: "<= 56.7"
  track_pos_rms_mm: "<= 19.0"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
  shots_refused_heat: ">= 1"
