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
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 17/19/19/19/18 shots
#   aim_error_rms 40.5 41.0 41.1 38.8 40.7 mrad; track_pos_rms 918.6 24.8 887.7 898.4 831.4 mm
#   detect_recall 0.726 0.726 0.726 0.728 0.728; detect_precision 0.995-1.000
#   attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# track_pos_rms is about 1 m on seeds 1, 3, 4, 5 (seed 2: 25 mm; 23 mm on seed 1 with
# camera.model=simple) while hit rate and aim error are as before; it all falls in the first
# 0.5 s (seed 1 cut to 0.5 s: 2.58 m, precision 0.973), before the first shot. Reported to
# the detector's owner; bounded at 1.25x the worst seed by the rule meanwhile.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 51.4"
  track_pos_rms_mm: "<= 1148.3"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
