# Hero (large armor) at 6 m, spinning slowly at 2 rad/s.
extends: ../base.yaml
name: hero_6m
duration: 3.0
enemy:
  type: hero
  position: [6.0, 0.0]
  spin: {kind: constant, rate: 2.0}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.688 of 16 shots, aim_error_rms 63.5 mrad, track_pos_rms 418.8 mm,
#   detect_recall 0.804, attitude_rms 0.117 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.53"
  aim_error_rms_mrad: "<= 95.3"
  track_pos_rms_mm: "<= 628.3"
  detect_recall: ">= 0.70"
  attitude_rms_deg: "<= 0.24"
