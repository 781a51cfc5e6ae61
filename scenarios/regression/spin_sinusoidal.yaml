# Variable-speed spin: 6 ± 3 rad/s, period 1.5 s, infantry at 4 m.
extends: ../base.yaml
name: spin_sinusoidal
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: sinusoidal, rate: 6.0, amplitude: 3.0, period: 1.5}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.94 0.89 0.89 0.83 0.94 of 18/19/18/18/17 shots
#   aim_error_rms 34.5 33.2 31.8 31.7 33.6 mrad; track_pos_rms 11.6 11.4 11.6 11.0 12.1 mm
#   detect_recall 0.723 0.729 0.723 0.727 0.726; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.73"
  aim_error_rms_mrad: "<= 43.2"
  track_pos_rms_mm: "<= 15.2"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
