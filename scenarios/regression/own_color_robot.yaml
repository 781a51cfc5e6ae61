# A robot of our own colour (lit plates, sticker 4) standing 3.1 m away beside the line of
# sight; the tracker must ignore it and track the enemy, an infantry spinning at 5 rad/s
# 4.0 m away. Dim hall.
extends: ../base.yaml
name: own_color_robot
duration: 3.0
enemy:
  position: [4.0, 0.3]
  spin: {kind: constant, rate: 5.0}
arena:
  lighting: dim_hall
  own_color_robot: {enabled: true, position: [3.0, -0.9], yaw: 0.4, number: 4}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 16/16/17/17/17 shots
#   aim_error_rms 41.4 43.5 41.8 42.9 44.5 mrad; track_pos_rms 14.6 13.6 12.2 13.2 15.1 mm
#   detect_recall 0.719 0.723 0.721 0.723 0.719; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Precision 1.000: the own robot's plates are never taken for the enemy's.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 55.6"
  track_pos_rms_mm: "<= 18.9"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
