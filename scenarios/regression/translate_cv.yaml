# Non-spinning infantry at ~3.5 m crossing sideways at a constant 1 m/s.
extends: ../base.yaml
name: translate_cv
duration: 3.0
enemy:
  position: [3.5, -1.2]
  spin: {kind: constant, rate: 0.0}
  translation:
    kind: constant_velocity
    velocity: [0.0, 0.8]   # m/s

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.96 0.96 0.96 0.96 1.00 of 25/27/26/27/26 shots
#   aim_error_rms 51.3 35.7 37.7 34.6 36.9 mrad; track_pos_rms 27.6 22.3 20.2 16.6 25.0 mm
#   detect_recall min 0.530; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.86"
  aim_error_rms_mrad: "<= 64.2"
  track_pos_rms_mm: "<= 34.5"
  detect_recall: ">= 0.48"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
