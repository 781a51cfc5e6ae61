# Hero (large armor) at 6 m, spinning slowly at 2 rad/s.
extends: ../base.yaml
name: hero_6m
duration: 3.0
enemy:
  type: hero
  position: [6.0, 0.0]
  spin: {kind: constant, rate: 2.0}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.600 of 20 shots, aim_error_rms 33.1 mrad, track_pos_rms 376.9 mm,
#   detect_recall 0.797, attitude_rms 0.117 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.44"
  aim_error_rms_mrad: "<= 49.7"
  track_pos_rms_mm: "<= 565.4"
  detect_recall: ">= 0.69"
  attitude_rms_deg: "<= 0.24"
