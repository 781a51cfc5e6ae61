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
# Measured 2026-12-18, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.90 0.86 0.90 0.91 0.81 of 21/21/21/22/21 shots
#   aim_error_rms 40.7 40.3 40.1 40.3 41.0 mrad; track_pos_rms 9.0 8.6 8.5 7.1 10.3 mm
#   detect_recall 0.731 0.728 0.726 0.728 0.724; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Recall 0.73, as in the dim hall (the old detector's was 0.38-0.41: it lost plates to the lit
# sticker print between the bars); hit rate 0.70-0.79 (the old detector: 0.60-0.68). With the
# calibrated camera the bars' glow lights the sticker: the pair tests keep those pieces out
# (docs/detector.md), track error 10-14 mm.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.70"
  aim_error_rms_mrad: "<= 51.3"
  track_pos_rms_mm: "<= 13.0"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
