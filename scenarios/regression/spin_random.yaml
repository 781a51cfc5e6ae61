# Variable-speed spin: a random rate in [2, 9] rad/s every 0.4 s (seeded), infantry at 4 m.
extends: ../base.yaml
name: spin_random
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: random, min_rate: 2.0, max_rate: 9.0, hold: 0.4}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.737 of 19 shots, aim_error_rms 39.6 mrad, track_pos_rms 35.3 mm,
#   detect_recall 0.720, attitude_rms 0.115 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.58"
  aim_error_rms_mrad: "<= 59.5"
  track_pos_rms_mm: "<= 52.9"
  detect_recall: ">= 0.62"
  attitude_rms_deg: "<= 0.23"
