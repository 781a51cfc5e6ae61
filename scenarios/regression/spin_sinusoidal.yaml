# Variable-speed spin: 6 ± 3 rad/s, period 1.5 s, infantry at 4 m.
extends: ../base.yaml
name: spin_sinusoidal
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: sinusoidal, rate: 6.0, amplitude: 3.0, period: 1.5}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.706 of 17 shots, aim_error_rms 56.1 mrad, track_pos_rms 80.0 mm,
#   detect_recall 0.740, attitude_rms 0.114 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.55"
  aim_error_rms_mrad: "<= 84.2"
  track_pos_rms_mm: "<= 120.0"
  detect_recall: ">= 0.63"
  attitude_rms_deg: "<= 0.23"
