# A brightly lit hall (a lab at normal exposure): grey surroundings, bright stickers;
# infantry spinning at 3 rad/s and strafing, 3.5 m away.
extends: ../base.yaml
name: bright_hall
duration: 3.0
enemy:
  position: [3.5, 0.0]
  spin: {kind: constant, rate: 3.0}
  translation: {kind: strafe, axis: [0.0, 1.0], amplitude: 0.4, period: 2.0}
arena:
  lighting: bright_hall

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.63 0.68 0.60 0.67 0.67 of 19/19/15/18/15 shots
#   aim_error_rms 52.7 57.3 56.4 55.9 56.3 mrad; track_pos_rms 21.9 31.1 18.2 30.4 39.7 mm
#   detect_recall 0.401 0.413 0.389 0.384 0.385 (about half the dim hall's: the detector loses
#   plates in bright light); attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.50"
  aim_error_rms_mrad: "<= 71.6"
  track_pos_rms_mm: "<= 49.6"
  detect_recall: ">= 0.33"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
