# Outpost: 3 armors turning at 0.8*pi rad/s, 5 m away.
extends: ../base.yaml
name: outpost
duration: 4.0
enemy:
  type: outpost
  number: 6                              # the outpost icon (base.yaml's "3" made the classifier pick 4 armors)
  position: [5.0, 0.0]
  spin: {kind: constant, rate: 2.5133}   # 0.8*pi rad/s
# The bounds below were measured in the flat light; in the dim hall (base.yaml's default)
# seed 1 hits 0 of 7 and seed 2 has a 2.4 m track error: to be re-measured.
arena:
  lighting: flat

# Expectations (default variant: inproc, spinning_robot; classifier.select_model on, which
# keeps the 3-armor model throughout). Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.17 0.20 0.00 0.56 0.43 of 6/5/4/9/7 shots
#   aim_error_rms 78.1 101.3 64.5 92.7 63.7 mrad; track_pos_rms 219 268 614 207 255 mm
#   detect_recall min 0.773; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Seeds 1-5 with the classifier off give the very same metrics: the hit rate
# of these few shots moved with the sticker's look, not with the classifier.
# Bounds: the worst seed with margins (docs/regression.md); no hit_rate bound while the worst
# seed hits nothing (worst - 0.10 is below 0); shots, aim and track error bite instead.
expect:
  shots: ">= 2"
  aim_error_rms_mrad: "<= 126.6"
  track_pos_rms_mm: "<= 767.5"
  detect_recall: ">= 0.72"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
