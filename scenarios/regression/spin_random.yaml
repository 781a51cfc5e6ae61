# Variable-speed spin: a random rate in [2, 9] rad/s every 0.4 s (seeded), infantry at 4 m.
extends: ../base.yaml
name: spin_random
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: random, min_rate: 2.0, max_rate: 9.0, hold: 0.4}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 0.89 0.91 1.00 1.00 of 20/19/22/18/15 shots
#   aim_error_rms 37.0 38.0 37.8 38.1 38.9 mrad; track_pos_rms 11.8 15.2 12.9 14.0 14.0 mm
#   detect_recall 0.722 0.721 0.724 0.722 0.726; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.79"
  aim_error_rms_mrad: "<= 48.7"
  track_pos_rms_mm: "<= 19.0"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
