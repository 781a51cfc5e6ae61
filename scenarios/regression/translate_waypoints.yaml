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
#   hit_rate 0.73 0.73 0.74 0.75 0.73 of 22/22/23/24/22 shots
#   aim_error_rms 56.9 55.3 55.1 53.8 54.5 mrad; track_pos_rms 8.9 7.3 12.8 9.3 10.4 mm
#   detect_recall 0.566 0.566 0.566 0.566 0.566; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.62"
  aim_error_rms_mrad: "<= 71.2"
  track_pos_rms_mm: "<= 16.1"
  detect_recall: ">= 0.51"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
