# 10 % of camera frames dropped (seeded); infantry at 4 m spinning at 5 rad/s.
extends: ../base.yaml
name: frame_drops
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
camera:
  drop_rate: 0.1

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 0.94 0.76 1.00 1.00 of 17/16/17/17/17 shots
#   aim_error_rms 51.0 79.6 36.6 51.2 50.9 mrad; track_pos_rms 18.0 38.7 18.0 21.6 21.5 mm
#   detect_recall min 0.739; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.66"
  aim_error_rms_mrad: "<= 99.5"
  track_pos_rms_mm: "<= 48.4"
  detect_recall: ">= 0.68"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
