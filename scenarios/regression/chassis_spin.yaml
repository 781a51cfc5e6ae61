# Our own chassis spins at 4 rad/s under the gimbal; the enemy (3.5 m) spins at 3 rad/s.
extends: ../base.yaml
name: chassis_spin
duration: 3.0
enemy:
  position: [3.5, 0.0]
  spin: {kind: constant, rate: 3.0}
chassis:
  spin: {kind: constant, rate: 4.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 19/19/21/17/19 shots
#   aim_error_rms 40.4 40.5 40.3 41.2 40.6 mrad; track_pos_rms 11.7 11.4 10.4 8.6 12.4 mm
#   detect_recall 0.728 0.723 0.730 0.730 0.730; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# track_pos_rms was about 1 m on seeds 1, 3, 4, 5 before the calibrated camera (main d31c7d5:
# all in the first 0.5 s, before the first shot); 9-12 mm now.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 51.6"
  track_pos_rms_mm: "<= 15.6"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
