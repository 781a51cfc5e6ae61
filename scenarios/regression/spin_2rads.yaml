# Infantry spinning in place at a constant 2 rad/s, 3.0 m away.
extends: ../base.yaml
name: spin_2rads
duration: 3.0
enemy:
  position: [3.0, 0.0]
  spin: {kind: constant, rate: 2.0}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 1.000 of 25 shots, aim_error_rms 32.9 mrad, track_pos_rms 8.9 mm,
#   detect_recall 0.733, attitude_rms 0.113 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.85"
  aim_error_rms_mrad: "<= 49.3"
  track_pos_rms_mm: "<= 13.5"
  detect_recall: ">= 0.63"
  attitude_rms_deg: "<= 0.23"
