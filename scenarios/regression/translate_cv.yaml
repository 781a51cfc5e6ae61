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
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 26/25/26/26/26 shots
#   aim_error_rms 34.7 34.6 32.1 34.6 33.6 mrad; track_pos_rms 50.8 55.2 52.2 41.4 40.5 mm
#   detect_recall 0.530 0.527 0.528 0.530 0.530; detect_precision 1.000-1.000
#   attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 43.4"
  track_pos_rms_mm: "<= 69.1"
  detect_recall: ">= 0.47"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
