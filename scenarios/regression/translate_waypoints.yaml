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

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.70 0.73 0.68 0.61 0.64 of 23/22/22/23/25 shots
#   aim_error_rms 57.9 60.2 67.7 61.2 55.2 mrad; track_pos_rms 98.8 88.7 100.8 76.7 49.9 mm
#   detect_recall min 0.567; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.50"
  aim_error_rms_mrad: "<= 84.7"
  track_pos_rms_mm: "<= 126.0"
  detect_recall: ">= 0.51"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
