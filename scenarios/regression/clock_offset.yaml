# The camera clock runs 3 ms behind the IMU clock and the tracker does not know it, so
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

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.556 of 18 shots, aim_error_rms 54.4 mrad, track_pos_rms 28.8 mm,
#   detect_recall 0.750, attitude_rms 0.113 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.40"
  aim_error_rms_mrad: "<= 81.6"
  track_pos_rms_mm: "<= 43.3"
  detect_recall: ">= 0.65"
  attitude_rms_deg: "<= 0.23"
