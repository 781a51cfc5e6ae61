# The camera stamps frames 3 ms early (before mid-exposure) and the tracker does not know it, so
# every frame is looked up 3 ms too early in the pose history. Infantry at 4 m spinning at
# 5 rad/s and strafing, so that the gimbal must turn and a timing error shows as aim error.
extends: ../base.yaml
name: clock_offset
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
  translation: {kind: strafe, axis: [0.0, 1.0], amplitude: 0.5, period: 2.0}
camera:
  clock_offset_ms: -3.0

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.53 0.41 0.37 0.36 0.41 of 17/17/19/14/17 shots
#   aim_error_rms 58.0 68.1 59.8 76.6 56.4 mrad; track_pos_rms 39.9 59.3 29.6 123.3 32.6 mm
#   detect_recall min 0.740; attitude_rms max 0.211 deg; clock_map_error max 86.5 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.25"
  aim_error_rms_mrad: "<= 95.8"
  track_pos_rms_mm: "<= 154.2"
  detect_recall: ">= 0.69"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
