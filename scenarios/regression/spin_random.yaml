# Variable-speed spin: a random rate in [2, 9] rad/s every 0.4 s (seeded), infantry at 4 m.
extends: ../base.yaml
name: spin_random
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: random, min_rate: 2.0, max_rate: 9.0, hold: 0.4}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.81 0.53 0.62 0.81 1.00 of 16/19/16/16/15 shots
#   aim_error_rms 35.2 48.0 58.8 33.6 38.4 mrad; track_pos_rms 89.0 93.9 106.2 98.5 85.3 mm
#   detect_recall 0.722 0.723 0.704 0.722 0.727; detect_precision 1.000-1.000
#   attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.42"
  aim_error_rms_mrad: "<= 73.5"
  track_pos_rms_mm: "<= 132.8"
  detect_recall: ">= 0.65"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
