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
#   hit_rate 0.96 1.00 0.96 1.00 0.96 of 27/26/28/26/27 shots
#   aim_error_rms 32.3 34.8 32.8 35.0 37.4 mrad; track_pos_rms 47.7 71.2 70.5 37.5 40.7 mm
#   detect_recall 0.527 0.530 0.528 0.530 0.528; detect_precision 1.000-1.000
#   attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.86"
  aim_error_rms_mrad: "<= 46.7"
  track_pos_rms_mm: "<= 89.1"
  detect_recall: ">= 0.47"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
