# Outpost: 3 armors turning at 0.8*pi rad/s, 5 m away.
extends: ../base.yaml
name: outpost
duration: 4.0
enemy:
  type: outpost
  position: [5.0, 0.0]
  spin: {kind: constant, rate: 2.5133}   # 0.8*pi rad/s

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.400 of 5 shots, aim_error_rms 41.4 mrad, track_pos_rms 654.7 mm,
#   detect_recall 0.818, attitude_rms 0.113 deg.
# Margins: hit_rate -0.25 (few shots), aim and track error x1.5, detect_recall -0.10, attitude x2, shots x0.5.
expect:
  hit_rate: ">= 0.15"
  shots: ">= 2"
  aim_error_rms_mrad: "<= 62.1"
  track_pos_rms_mm: "<= 982.1"
  detect_recall: ">= 0.71"
  attitude_rms_deg: "<= 0.23"
