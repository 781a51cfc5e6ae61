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
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 0.94 0.93 of 17/16/16/17/15 shots
#   aim_error_rms 40.2 40.6 39.0 40.4 43.8 mrad; track_pos_rms 21.6 20.6 18.7 19.9 22.6 mm
#   detect_recall 0.707 0.707 0.709 0.709 0.705; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Precision 1.000: the own robot's plates are never taken for the enemy's.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.83"
  aim_error_rms_mrad: "<= 54.8"
  track_pos_rms_mm: "<= 28.3"
  detect_recall: ">= 0.65"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
