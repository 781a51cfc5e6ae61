# Infantry spinning in place at a constant 5 rad/s, 4.0 m away.
extends: ../base.yaml
name: spin_5rads
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 0.82 1.00 1.00 of 17/17/17/17/17 shots
#   aim_error_rms 49.9 51.0 36.7 50.8 50.1 mrad; track_pos_rms 20.0 23.5 19.2 19.0 19.4 mm
#   detect_recall min 0.738; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.72"
  aim_error_rms_mrad: "<= 63.8"
  track_pos_rms_mm: "<= 29.4"
  detect_recall: ">= 0.68"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
