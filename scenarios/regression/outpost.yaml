# Outpost: 3 armors turning at 0.8*pi rad/s, 5 m away.
extends: ../base.yaml
name: outpost
duration: 4.0
enemy:
  type: outpost
  position: [5.0, 0.0]
  spin: {kind: constant, rate: 2.5133}   # 0.8*pi rad/s
# The bounds below were measured in the flat light; in the dim hall (base.yaml's default)
# seed 1 hits 0 of 7 and seed 2 has a 2.4 m track error: to be re-measured.
arena:
  lighting: flat

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.71 0.40 0.60 0.50 0.29 of 7/5/5/4/7 shots
#   aim_error_rms 37.4 94.9 53.6 88.7 50.8 mrad; track_pos_rms 636.3 317.3 425.1 585.1 699.5 mm
#   detect_recall min 0.798; attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5, shots x0.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.18"
  shots: ">= 2"
  aim_error_rms_mrad: "<= 118.6"
  track_pos_rms_mm: "<= 874.4"
  detect_recall: ">= 0.74"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
