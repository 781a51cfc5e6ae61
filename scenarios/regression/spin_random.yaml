# Variable-speed spin: a random rate in [2, 9] rad/s every 0.4 s (seeded), infantry at 4 m.
extends: ../base.yaml
name: spin_random
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: random, min_rate: 2.0, max_rate: 9.0, hold: 0.4}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 0.70 0.78 0.94 0.88 of 18/20/23/18/16 shots
#   aim_error_rms 35.5 38.0 36.3 38.5 37.1 mrad; track_pos_rms 28.6 29.5 25.2 27.6 31.4 mm
#   detect_recall 0.719 0.721 0.720 0.724 0.727; detect_precision 1.000-1.000
#   attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.60"
  aim_error_rms_mrad: "<= 48.2"
  track_pos_rms_mm: "<= 39.3"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
