# Non-spinning infantry driving a zig-zag of waypoints at 1.5 m/s, 3-5 m away.
extends: ../base.yaml
name: translate_waypoints
duration: 3.0
enemy:
  position: [3.0, -0.8]
  spin: {kind: constant, rate: 0.0}
  translation:
    kind: waypoints
    waypoints: [[4.0, 0.2], [4.5, -0.6], [3.5, 0.8]]
    speed: 1.5             # m/s

# Expectations from the default variant (inproc, spinning_robot), seed 1. Measured:
#   hit_rate 0.625 of 24 shots, aim_error_rms 58.7 mrad, track_pos_rms 65.7 mm,
#   detect_recall 0.567, attitude_rms 0.113 deg.
# Margins: hit_rate -0.15, aim and track error x1.5, detect_recall -0.10, attitude x2.
expect:
  hit_rate: ">= 0.47"
  aim_error_rms_mrad: "<= 88.2"
  track_pos_rms_mm: "<= 98.5"
  detect_recall: ">= 0.46"
  attitude_rms_deg: "<= 0.23"
