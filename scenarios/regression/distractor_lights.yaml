# Lights that look like bars: LED strips in the enemy's colour on the field elements behind
# and beside the enemy (two long horizontal barrier strips, one short upright strip) and a
# screen at the field side; dim hall. Infantry spinning at 5 rad/s, 4.0 m away.
extends: ../base.yaml
name: distractor_lights
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
arena:
  lighting: dim_hall
  led_strips:
    - {position: [5.5, 1.3, 0.12], yaw: 3.1416, length: 1.2}
    - {position: [5.5, -1.3, 0.12], yaw: 3.1416, length: 1.2}
    - {position: [4.6, -1.2, 0.30], yaw: 3.1416, vertical: true, length: 0.08, width: 0.012}
  screen: {enabled: true, position: [7.0, -2.5, 1.2], yaw: 3.1416, size: [1.6, 0.9]}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 18/18/18/18/17 shots
#   aim_error_rms 41.8 44.6 42.0 43.2 44.8 mrad; track_pos_rms 12.9 13.5 12.8 13.5 12.5 mm
#   detect_recall 0.724 0.728 0.726 0.724 0.724; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Precision 1.000: the strips and the screen are never taken for plates; every metric is the
# same as spin_5rads' (same motion, same seeds) to the last digit.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 56.1"
  track_pos_rms_mm: "<= 16.9"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
