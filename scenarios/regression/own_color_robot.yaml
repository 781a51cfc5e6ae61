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

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.94 0.95 0.76 1.00 0.83 of 18/19/17/19/18 shots
#   aim_error_rms 48.6 48.8 38.0 51.3 53.2 mrad; track_pos_rms 24.1 19.9 29.5 17.9 51.1 mm
#   detect_recall min 0.723 (precision 1.000: the own robot's plates are never taken for the
#   enemy's); attitude_rms max 0.207 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.66"
  aim_error_rms_mrad: "<= 66.5"
  track_pos_rms_mm: "<= 63.9"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
