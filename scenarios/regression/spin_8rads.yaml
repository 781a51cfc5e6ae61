# Infantry spinning in place at a constant 8 rad/s, 5.0 m away.
extends: ../base.yaml
name: spin_8rads
duration: 3.0
enemy:
  position: [5.0, 0.0]
  spin: {kind: constant, rate: 8.0}

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 0.80 0.93 0.94 0.93 of 15/15/15/16/15 shots
#   aim_error_rms 23.2 53.0 36.6 27.0 28.4 mrad; track_pos_rms 30.9 67.5 23.2 24.6 47.9 mm
#   detect_recall min 0.753; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.70"
  aim_error_rms_mrad: "<= 66.4"
  track_pos_rms_mm: "<= 84.4"
  detect_recall: ">= 0.70"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
