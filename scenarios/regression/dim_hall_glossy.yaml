# A dark match hall with a polished floor that mirrors the light bars: infantry spinning at
# 5 rad/s, 4.0 m away. The bars' reflections on the floor sit below every plate.
extends: ../base.yaml
name: dim_hall_glossy
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
arena:
  lighting: dim_hall
  floor: {glossy: true, reflectance: 0.25}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 18/18/17/18/17 shots
#   aim_error_rms 42.0 44.6 42.5 44.8 44.8 mrad; track_pos_rms 12.8 13.9 12.9 13.8 12.6 mm
#   detect_recall 0.726 0.726 0.728 0.726 0.726; detect_precision 0.869-0.902
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Precision 0.89-0.91 with the calibrated camera and the classifier retrained on its frames
# (0.67-0.68 before, 0.50 with the first detector): some floor reflections still pass as
# plates, but no seed follows one. The precision bound (worst - 0.05) makes more false plates fail.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 56.1"
  track_pos_rms_mm: "<= 17.5"
  detect_recall: ">= 0.67"
  detect_precision: ">= 0.81"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
