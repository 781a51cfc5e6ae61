# Outpost: 3 armors turning at 0.8*pi rad/s, 5 m away.
extends: ../base.yaml
name: outpost
duration: 4.0
enemy:
  type: outpost
  number: 6                              # the outpost icon (base.yaml's "3" made the classifier pick 4 armors)
  position: [5.0, 0.0]
  spin: {kind: constant, rate: 2.5133}   # 0.8*pi rad/s

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.89 0.90 1.00 0.90 0.50 of 9/10/6/10/8 shots
#   aim_error_rms 15.4 18.3 60.0 16.5 46.4 mrad; track_pos_rms 206 91.6 139.0 97.4 109.6 mm
#   detect_recall 0.645 0.700 0.631 0.695 0.680; detect_precision 1.000-1.000
#   attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# In the dim hall now (it had arena.lighting: flat because the old detector hit 0 of 7 here).
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.40"
  shots: ">= 3"
  aim_error_rms_mrad: "<= 75.1"
  track_pos_rms_mm: "<= 257"
  detect_recall: ">= 0.58"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
