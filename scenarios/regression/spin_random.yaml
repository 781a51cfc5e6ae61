# Variable-speed spin: a random rate in [2, 9] rad/s every 0.4 s (seeded), infantry at 4 m.
extends: ../base.yaml
name: spin_random
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: random, min_rate: 2.0, max_rate: 9.0, hold: 0.4}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 0.89 0.86 0.89 1.00 of 21/18/21/19/16 shots
#   aim_error_rms 36.1 36.9 36.8 37.9 39.1 mrad; track_pos_rms 13.4 15.7 12.9 14.4 12.9 mm
#   detect_recall 0.720 0.719 0.724 0.719 0.727; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.75"
  aim_error_rms_mrad: "<= 49.0"
  track_pos_rms_mm: "<= 19.7"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
