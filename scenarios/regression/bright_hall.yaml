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

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.86 0.86 0.90 0.90 0.81 of 21 shots each
#   aim_error_rms 40.6 40.5 40.0 40.0 41.4 mrad; track_pos_rms 8.8 8.8 8.9 6.7 9.9 mm
#   detect_recall 0.731 0.724 0.726 0.731 0.726; detect_precision 0.998-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Recall 0.73, as in the dim hall (the old detector's was 0.38-0.41: it lost plates to the lit
# sticker print between the bars); hit rate 0.70-0.79 (the old detector: 0.60-0.68). With the
# calibrated camera the bars' glow lights the sticker: the pair tests keep those pieces out
# (docs/detector.md), track error 10-14 mm.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.70"
  aim_error_rms_mrad: "<= 51.8"
  track_pos_rms_mm: "<= 12.4"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
