# Variable-speed spin: 6 ± 3 rad/s, period 1.5 s, infantry at 4 m.
extends: ../base.yaml
name: spin_sinusoidal
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: sinusoidal, rate: 6.0, amplitude: 3.0, period: 1.5}

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.50 0.58 0.61 0.47 0.71 of 18/19/18/17/17 shots
#   aim_error_rms 55.7 41.8 41.9 58.3 41.0 mrad; track_pos_rms 78.1 50.1 48.4 55.5 49.8 mm
#   detect_recall min 0.735; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.37"
  aim_error_rms_mrad: "<= 72.9"
  track_pos_rms_mm: "<= 97.7"
  detect_recall: ">= 0.68"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
