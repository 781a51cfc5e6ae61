# Variable-speed spin: a random rate in [2, 9] rad/s every 0.4 s (seeded), infantry at 4 m.
extends: ../base.yaml
name: spin_random
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: random, min_rate: 2.0, max_rate: 9.0, hold: 0.4}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.944 of 18 shots, aim_error_rms 37.8 mrad, track_pos_rms 32.1 mm,
#   detect_recall 0.739, attitude_rms 0.115 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.79"
  aim_error_rms_mrad: "<= 56.8"
  track_pos_rms_mm: "<= 48.2"
  detect_recall: ">= 0.63"
  attitude_rms_deg: "<= 0.23"
