# Our own chassis spins at 4 rad/s under the gimbal; the enemy (3.5 m) spins at 3 rad/s.
extends: ../base.yaml
name: chassis_spin
duration: 3.0
enemy:
  position: [3.5, 0.0]
  spin: {kind: constant, rate: 3.0}
chassis:
  spin: {kind: constant, rate: 4.0}

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.909 of 22 shots, aim_error_rms 43.1 mrad, track_pos_rms 17.9 mm,
#   detect_recall 0.730, attitude_rms 0.113 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.75"
  aim_error_rms_mrad: "<= 64.7"
  track_pos_rms_mm: "<= 26.9"
  detect_recall: ">= 0.62"
  attitude_rms_deg: "<= 0.23"
