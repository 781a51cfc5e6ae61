# Non-spinning infantry at ~3.5 m crossing sideways at a constant 1 m/s.
extends: ../base.yaml
name: translate_cv
duration: 3.0
enemy:
  position: [3.5, -1.2]
  spin: {kind: constant, rate: 0.0}
  translation:
    kind: constant_velocity
    velocity: [0.0, 0.8]   # m/s

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.962 of 26 shots, aim_error_rms 37.2 mrad, track_pos_rms 20.7 mm,
#   detect_recall 0.535, attitude_rms 0.112 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.81"
  aim_error_rms_mrad: "<= 55.8"
  track_pos_rms_mm: "<= 31.0"
  detect_recall: ">= 0.43"
  attitude_rms_deg: "<= 0.23"
