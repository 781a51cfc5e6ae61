# Infantry spinning in place at a constant 2 rad/s, 3.0 m away.
extends: ../base.yaml
name: spin_2rads
duration: 3.0
enemy:
  position: [3.0, 0.0]
  spin: {kind: constant, rate: 2.0}

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 0.92 0.96 1.00 of 24/24/24/25/25 shots
#   aim_error_rms 32.8 32.4 31.8 31.4 33.1 mrad; track_pos_rms 7.8 10.7 13.2 7.2 10.2 mm
#   detect_recall min 0.731; attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.81"
  aim_error_rms_mrad: "<= 41.5"
  track_pos_rms_mm: "<= 16.6"
  detect_recall: ">= 0.68"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
