# Infantry spinning in place at a constant 8 rad/s, 5.0 m away.
extends: ../base.yaml
name: spin_8rads
duration: 3.0
enemy:
  position: [5.0, 0.0]
  spin: {kind: constant, rate: 8.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.86 0.93 0.79 0.93 0.92 of 14/15/14/15/13 shots
#   aim_error_rms 51.0 29.6 41.2 26.1 31.3 mrad; track_pos_rms 122.6 99.5 99.2 101.5 91.1 mm
#   detect_recall 0.709 0.726 0.731 0.726 0.726; detect_precision 1.000-1.000
#   attitude_rms max 0.207 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.68"
  aim_error_rms_mrad: "<= 63.8"
  track_pos_rms_mm: "<= 153.3"
  detect_recall: ">= 0.65"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
