# Infantry spinning in place at a constant 2 rad/s, 3.0 m away.
extends: ../base.yaml
name: spin_2rads
duration: 3.0
enemy:
  position: [3.0, 0.0]
  spin: {kind: constant, rate: 2.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 23/25/22/23/24 shots
#   aim_error_rms 30.9 30.7 30.6 30.8 30.8 mrad; track_pos_rms 5.5 5.5 5.2 4.2 8.5 mm
#   detect_recall 0.731 0.729 0.731 0.731 0.731; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 38.6"
  track_pos_rms_mm: "<= 10.7"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
