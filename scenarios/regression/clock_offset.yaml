# The camera stamps frames 3 ms early (before mid-exposure) and the tracker does not know it, so
# every frame is looked up 3 ms too early in the pose history. Infantry at 4 m spinning at
# 5 rad/s and strafing, so that the gimbal must turn and a timing error shows as aim error.
extends: ../base.yaml
name: clock_offset
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
  translation: {kind: strafe, axis: [0.0, 1.0], amplitude: 0.5, period: 2.0}
camera:
  clock_offset_ms: -3.0

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.80 0.75 0.80 0.69 0.73 of 15/16/15/16/15 shots
#   aim_error_rms 46.4 44.9 45.8 45.4 44.8 mrad; track_pos_rms 15.2 13.4 13.2 14.9 15.4 mm
#   detect_recall 0.725 0.725 0.726 0.723 0.723; detect_precision 1.000-1.000
#   attitude_rms max 0.211 deg; clock_map_error max 86.5 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.58"
  aim_error_rms_mrad: "<= 58.1"
  track_pos_rms_mm: "<= 19.3"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
