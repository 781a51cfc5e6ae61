# Hero (large armor) at 6 m, spinning slowly at 2 rad/s.
extends: ../base.yaml
name: hero_6m
duration: 3.0
enemy:
  type: hero
  position: [6.0, 0.0]
  spin: {kind: constant, rate: 2.0}

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.56 0.73 0.56 0.53 0.88 of 16/11/16/15/16 shots
#   aim_error_rms 65.7 47.7 48.6 38.5 46.4 mrad; track_pos_rms 468.5 346.2 354.8 367.3 438.4 mm
#   detect_recall min 0.799; attitude_rms max 0.207 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5, shots x0.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.43"
  shots: ">= 5"
  aim_error_rms_mrad: "<= 82.2"
  track_pos_rms_mm: "<= 585.6"
  detect_recall: ">= 0.74"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
