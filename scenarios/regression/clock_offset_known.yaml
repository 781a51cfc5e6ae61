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

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.80 0.88 0.72 0.79 0.79 of 15/16/18/14/14 shots
#   aim_error_rms 49.9 50.9 49.8 50.0 50.3 mrad; track_pos_rms 11.0 10.7 10.6 10.6 10.3 mm
#   detect_recall 0.730 0.725 0.725 0.725 0.723; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# With the MCU's chassis velocity (0.02 m/s odometry noise on a still chassis, 2026-12-16):
#   hit_rate 0.65 0.61 0.56 0.65 0.59 of 17/18/18/17/17 shots; aim_error_rms 55.5 58.3 72.0
#   59.5 59.8 mrad; track_pos_rms 88.5 80.4 116.5 76.4 84.0 mm (mean hit rate 0.49 against
#   0.51: the loop's seed-to-seed chaos; without the noise seed 1 is bit-identical to before)
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.62"
  aim_error_rms_mrad: "<= 63.7"
  track_pos_rms_mm: "<= 13.8"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
