# Hero (large armor) at 6 m, spinning slowly at 2 rad/s.
extends: ../base.yaml
name: hero_6m
duration: 3.0
enemy:
  type: hero
  position: [6.0, 0.0]
  spin: {kind: constant, rate: 2.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.62 0.71 0.82 0.70 0.75 of 16/14/17/23/16 shots
#   aim_error_rms 52.2 45.6 38.3 43.3 41.7 mrad; track_pos_rms 385 369 444 527 305 mm
#   detect_recall 0.824 0.822 0.841 0.829 0.841; detect_precision 0.998-1.000
#   attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.52"
  aim_error_rms_mrad: "<= 65.3"
  track_pos_rms_mm: "<= 660"
  detect_recall: ">= 0.77"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
