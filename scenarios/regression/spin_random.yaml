# Variable-speed spin: a random rate in [2, 9] rad/s every 0.4 s (seeded), infantry at 4 m.
extends: ../base.yaml
name: spin_random
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: random, min_rate: 2.0, max_rate: 9.0, hold: 0.4}

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.80 0.58 0.78 0.58 0.88 of 20/19/18/19/16 shots
#   aim_error_rms 37.6 43.4 32.3 38.5 36.1 mrad; track_pos_rms 27.3 37.0 45.1 40.3 34.4 mm
#   detect_recall min 0.734; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.47"
  aim_error_rms_mrad: "<= 54.2"
  track_pos_rms_mm: "<= 56.4"
  detect_recall: ">= 0.68"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
