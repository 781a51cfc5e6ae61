# Variable-speed spin: a random rate in [2, 9] rad/s every 0.4 s (seeded), infantry at 4 m.
extends: ../base.yaml
name: spin_random
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: random, min_rate: 2.0, max_rate: 9.0, hold: 0.4}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 0.89 0.82 0.89 1.00 of 21/19/22/19/15 shots
#   aim_error_rms 36.6 38.1 37.0 37.6 39.5 mrad; track_pos_rms 17.9 21.1 17.3 19.6 19.3 mm
#   detect_recall 0.705 0.709 0.708 0.703 0.714; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.71"
  aim_error_rms_mrad: "<= 49.4"
  track_pos_rms_mm: "<= 26.4"
  detect_recall: ">= 0.65"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
