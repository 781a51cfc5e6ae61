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
# Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.71 0.64 0.68 0.58 0.62 of 21/25/22/24/24 shots
#   aim_error_rms 48.7 56.7 57.6 61.1 56.2 mrad; track_pos_rms 109.7 129.2 108.9 88.0 126.5 mm
#   detect_recall 0.567 0.567 0.567 0.567 0.567; detect_precision 1.000-1.000
#   attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.48"
  aim_error_rms_mrad: "<= 76.4"
  track_pos_rms_mm: "<= 161.6"
  detect_recall: ">= 0.51"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
