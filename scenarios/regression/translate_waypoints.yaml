# Non-spinning infantry driving a zig-zag of waypoints at 1.5 m/s, 3-5 m away.
extends: ../base.yaml
name: translate_waypoints
duration: 3.0
enemy:
  position: [3.0, -0.8]
  spin: {kind: constant, rate: 0.0}
  translation:
    kind: waypoints
    waypoints: [[4.0, 0.2], [4.5, -0.6], [3.5, 0.8]]
    speed: 1.5             # m/s

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.71 0.67 0.64 0.71 0.72 of 24/24/25/24/25 shots
#   aim_error_rms 57.1 54.8 55.6 57.1 53.8 mrad; track_pos_rms 70.1 62.2 71.3 70.7 60.6 mm
#   detect_recall 0.566 0.566 0.566 0.566 0.566; detect_precision 1.000-1.000
#   attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.54"
  aim_error_rms_mrad: "<= 71.5"
  track_pos_rms_mm: "<= 89.1"
  detect_recall: ">= 0.51"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
