# Variable-speed spin: a random rate in [2, 9] rad/s every 0.4 s (seeded), infantry at 4 m.
extends: ../base.yaml
name: spin_random
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: random, min_rate: 2.0, max_rate: 9.0, hold: 0.4}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 0.89 0.90 1.00 0.93 of 18/19/21/17/15 shots
#   aim_error_rms 36.0 38.2 37.2 38.3 37.1 mrad; track_pos_rms 28.8 28.1 25.2 27.8 31.1 mm
#   detect_recall 0.720 0.719 0.717 0.722 0.726; detect_precision 1.000-1.000
#   attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.79"
  aim_error_rms_mrad: "<= 47.9"
  track_pos_rms_mm: "<= 38.9"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
