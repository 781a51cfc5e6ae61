# Variable-speed spin: 6 ± 3 rad/s, period 1.5 s, infantry at 4 m.
extends: ../base.yaml
name: spin_sinusoidal
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: sinusoidal, rate: 6.0, amplitude: 3.0, period: 1.5}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.70 0.63 0.72 0.63 0.75 of 20/19/18/19/16 shots
#   aim_error_rms 32.4 38.5 38.5 35.7 72.6 mrad; track_pos_rms 94.3 98.8 98.3 99.2 107.9 mm
#   detect_recall 0.724 0.720 0.726 0.728 0.712; detect_precision 1.000-1.000
#   attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.53"
  aim_error_rms_mrad: "<= 90.8"
  track_pos_rms_mm: "<= 134.9"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
