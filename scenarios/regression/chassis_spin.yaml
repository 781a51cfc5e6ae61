# Our own chassis spins at 4 rad/s under the gimbal; the enemy (3.5 m) spins at 3 rad/s.
extends: ../base.yaml
name: chassis_spin
duration: 3.0
enemy:
  position: [3.5, 0.0]
  spin: {kind: constant, rate: 3.0}
chassis:
  spin: {kind: constant, rate: 4.0}

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.95 0.91 0.91 0.91 0.95 of 22/22/22/22/21 shots
#   aim_error_rms 44.0 42.5 38.5 43.5 49.4 mrad; track_pos_rms 21.3 13.6 17.0 13.8 33.6 mm
#   detect_recall min 0.728; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.80"
  aim_error_rms_mrad: "<= 61.8"
  track_pos_rms_mm: "<= 42.1"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
