# The camera stamps frames 4 ms late (after mid-exposure) and the tracker is configured with that
# offset: the result must equal the zero-offset run of the same motion. (Unconfigured, an
# offset above camera latency - IMU latency = 2 ms asks the pose history for a time it
# has no IMU sample for yet, and the tracker drops every frame: 0 shots.)
extends: ../base.yaml
name: clock_offset_known
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
  translation: {kind: strafe, axis: [0.0, 1.0], amplitude: 0.5, period: 2.0}
camera:
  clock_offset_ms: 4.0
tracker:
  pose_history: {camera_clock_offset_ms: 4.0}

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.53 0.47 0.53 0.59 0.40 of 17/19/17/17/20 shots
#   aim_error_rms 57.8 60.0 59.8 57.4 61.9 mrad; track_pos_rms 19.3 23.9 18.5 19.4 78.0 mm
#   detect_recall min 0.735; attitude_rms max 0.208 deg; clock_map_error max 86.7 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.30"
  aim_error_rms_mrad: "<= 77.4"
  track_pos_rms_mm: "<= 97.6"
  detect_recall: ">= 0.68"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
