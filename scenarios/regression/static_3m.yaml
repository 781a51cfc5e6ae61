# Static infantry at 3 m, not spinning: the easiest case; everything should hit.
extends: ../base.yaml
name: static_3m
duration: 2.0
enemy:
  position: [3.0, 0.0]
  spin: {kind: constant, rate: 0.0}

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 0.95 1.00 1.00 of 18/18/19/18/18 shots
#   aim_error_rms 8.5 9.3 12.3 7.1 11.7 mrad; track_pos_rms 9.4 9.4 9.6 8.5 9.6 mm
#   detect_recall min 1.000; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.84"
  aim_error_rms_mrad: "<= 15.4"
  track_pos_rms_mm: "<= 12.1"
  detect_recall: ">= 0.95"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
