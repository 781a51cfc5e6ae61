# Infantry spinning in place at a constant 5 rad/s, 4.0 m away.
extends: ../base.yaml
name: spin_5rads
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.895 of 19 shots, aim_error_rms 49.4 mrad, track_pos_rms 24.0 mm,
#   detect_recall 0.743, attitude_rms 0.114 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.74"
  aim_error_rms_mrad: "<= 74.2"
  track_pos_rms_mm: "<= 36.0"
  detect_recall: ">= 0.64"
  attitude_rms_deg: "<= 0.23"
