# Static infantry at 3 m, not spinning: the easiest case; everything should hit.
extends: ../base.yaml
name: static_3m
duration: 2.0
enemy:
  position: [3.0, 0.0]
  spin: {kind: constant, rate: 0.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-18, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 18/18/19/18/18 shots
#   aim_error_rms 7.7 6.9 5.9 7.4 7.0 mrad; track_pos_rms 4.8 4.4 3.6 3.4 4.0 mm
#   detect_recall 1.000 1.000 1.000 1.000 1.000; detect_precision 1.000-1.000
#   attitude_rms max 0.206 deg; clock_map_error max 86.6 us
# track_pos_rms 3-4 mm with the calibrated camera (12-14 mm before it; 60-68 mm with the
# realistic camera's bars before the known-pitch plate pose, 2026-12-16).
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 9.7"
  track_pos_rms_mm: "<= 6.1"
  detect_recall: ">= 0.95"
  attitude_rms_deg: "<= 0.31"
  clock_map_error_max_us: "<= 130"
