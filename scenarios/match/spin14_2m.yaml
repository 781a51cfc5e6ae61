# As spin7_2m at about 14 rad/s (12-16): real robots find it harder (about 10 s to kill
# against 8 s at 7 rad/s, TongjiSuperPower/sp_vision_25).
extends: spin7_2m.yaml
name: match_spin14_2m
enemy:
  spin: {rate: 14, min_rate: 12, max_rate: 16}

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 29 shots each (heat refuses 14-21 slots)
#   aim_error_rms 37.5 59.5 36.7 42.1 38.9 mrad; track_pos_rms 5.6 6.2 6.8 6.2 7.8 mm
#   detect_recall 0.720-0.724; attitude_rms max 0.211 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 74.4"
  track_pos_rms_mm: "<= 9.8"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
  shots_refused_heat: ">= 7"
