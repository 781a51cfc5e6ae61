# As spin7_2m at about 14 rad/s (12-16): real robots find it harder (about 10 s to kill
# against 8 s at 7 rad/s, TongjiSuperPower/sp_vision_25).
extends: spin7_2m.yaml
name: match_spin14_2m
enemy:
  spin: {rate: 14, min_rate: 12, max_rate: 16}

# Expectations (inproc, spinning_robot), measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 29 shots each (heat refuses 17-21 slots)
#   aim_error_rms 37.2 59.2 37.1 42.4 38.4 mrad; track_pos_rms 5.7 5.9 6.9 6.3 8.1 mm
#   detect_recall 0.720-0.726; attitude_rms max 0.211 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 74.0"
  track_pos_rms_mm: "<= 10.2"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
  shots_refused_heat: ">= 7"
