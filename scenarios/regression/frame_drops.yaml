# 10 % of camera frames dropped (seeded); infantry at 4 m spinning at 5 rad/s.
extends: ../base.yaml
name: frame_drops
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
camera:
  drop_rate: 0.1

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.882 of 17 shots, aim_error_rms 50.6 mrad, track_pos_rms 24.8 mm,
#   detect_recall 0.742, attitude_rms 0.115 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.73"
  aim_error_rms_mrad: "<= 75.9"
  track_pos_rms_mm: "<= 37.2"
  detect_recall: ">= 0.64"
  attitude_rms_deg: "<= 0.23"
