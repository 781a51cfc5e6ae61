# Infantry spinning in place at a constant 8 rad/s, 5.0 m away.
extends: ../base.yaml
name: spin_8rads
duration: 3.0
enemy:
  position: [5.0, 0.0]
  spin: {kind: constant, rate: 8.0}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 1.000 of 15 shots, aim_error_rms 24.8 mrad, track_pos_rms 31.4 mm,
#   detect_recall 0.750, attitude_rms 0.116 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.85"
  aim_error_rms_mrad: "<= 37.3"
  track_pos_rms_mm: "<= 47.1"
  detect_recall: ">= 0.64"
  attitude_rms_deg: "<= 0.24"
