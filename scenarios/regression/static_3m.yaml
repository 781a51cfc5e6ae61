# Static infantry at 3 m, not spinning: the easiest case; everything should hit.
extends: ../base.yaml
name: static_3m
duration: 2.0
enemy:
  position: [3.0, 0.0]
  spin: {kind: constant, rate: 0.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 0.95 1.00 1.00 of 18/18/19/18/17 shots
#   aim_error_rms 8.4 9.6 14.8 7.2 15.6 mrad; track_pos_rms 60.3 62.5 61.8 64.6 68.3 mm
#   detect_recall 1.000 1.000 1.000 1.000 1.000; detect_precision 1.000-1.000
#   attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# track_pos_rms 60-68 mm (was 8.5-9.6) follows PnP (67 mm on seed 1; 12 mm with
# camera.model=simple and the same detector): a range bias with the realistic camera's bars.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.84"
  aim_error_rms_mrad: "<= 19.5"
  track_pos_rms_mm: "<= 85.4"
  detect_recall: ">= 0.95"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
