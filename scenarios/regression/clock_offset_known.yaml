# The camera clock runs 4 ms ahead of the IMU clock and the tracker is configured with that
# offset: the result must equal the zero-offset run of the same motion. (Unconfigured, an
# offset above camera latency - IMU latency = 2 ms asks the pose history for a time it
# has no IMU sample for yet, and the tracker drops every frame: 0 shots.)
extends: ../base.yaml
name: clock_offset_known
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
  translation: {kind: strafe, axis: [0.0, 1.0], amplitude: 0.5, period: 2.0}
camera:
  clock_offset_ms: 4.0
tracker:
  pose_history: {camera_clock_offset_ms: 4.0}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.471 of 17 shots, aim_error_rms 58.0 mrad, track_pos_rms 20.6 mm,
#   detect_recall 0.745, attitude_rms 0.114 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.32"
  aim_error_rms_mrad: "<= 87.0"
  track_pos_rms_mm: "<= 31.0"
  detect_recall: ">= 0.64"
  attitude_rms_deg: "<= 0.23"
