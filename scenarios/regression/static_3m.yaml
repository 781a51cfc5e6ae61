# Static infantry at 3 m, not spinning: the easiest case; everything should hit.
extends: ../base.yaml
name: static_3m
duration: 2.0
enemy:
  position: [3.0, 0.0]
  spin: {kind: constant, rate: 0.0}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 1.000 of 18 shots, aim_error_rms 8.5 mrad, track_pos_rms 8.5 mm,
#   detect_recall 1.000, attitude_rms 0.117 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.85"
  aim_error_rms_mrad: "<= 12.8"
  track_pos_rms_mm: "<= 12.8"
  detect_recall: ">= 0.90"
  attitude_rms_deg: "<= 0.24"
