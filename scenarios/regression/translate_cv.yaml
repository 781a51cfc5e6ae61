# Non-spinning infantry at ~3.5 m crossing sideways at a constant 1 m/s.
extends: ../base.yaml
name: translate_cv
duration: 3.0
enemy:
  position: [3.5, -1.2]
  spin: {kind: constant, rate: 0.0}
  translation:
    kind: constant_velocity
    velocity: [0.0, 0.8]   # m/s

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-18, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 26/25/26/25/25 shots
#   aim_error_rms 35.5 35.1 35.2 37.0 35.5 mrad; track_pos_rms 8.7 8.8 9.4 12.7 12.4 mm
#   detect_recall 0.530 0.530 0.530 0.530 0.530; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 46.3"
  track_pos_rms_mm: "<= 16.0"
  detect_recall: ">= 0.48"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
