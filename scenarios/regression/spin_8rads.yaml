# Infantry spinning in place at a constant 8 rad/s, 5.0 m away.
extends: ../base.yaml
name: spin_8rads
duration: 3.0
enemy:
  position: [5.0, 0.0]
  spin: {kind: constant, rate: 8.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 0.93 of 14/14/14/14/15 shots
#   aim_error_rms 27.5 27.6 27.7 28.0 28.0 mrad; track_pos_rms 12.8 12.1 11.7 12.3 13.1 mm
#   detect_recall 0.726 0.727 0.721 0.729 0.724; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.83"
  aim_error_rms_mrad: "<= 35.1"
  track_pos_rms_mm: "<= 16.4"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
