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

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 0.76 0.00 1.00 of 17/17/17/18/17 shots
#   aim_error_rms 48.7 47.4 36.2 97.5 52.4 mrad; track_pos_rms 19.4 50.4 19.5 350 49.7 mm
#   detect_recall min 0.728; detect_precision 0.499-0.505: the detector takes every plate's
#   floor reflection for a plate (seed 4 tracks the reflection: no hits; the same run on the
#   matte floor hits 18 of 18); attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md); no hit_rate bound while the worst
# seed hits nothing (worst - 0.10 is below 0), a precision bound (worst - 0.05) instead, so
# that more false plates fail. Tighten both once the detector rejects reflections.
expect:
  shots: ">= 8"
  aim_error_rms_mrad: "<= 121.9"
  track_pos_rms_mm: "<= 438"
  detect_recall: ">= 0.67"
  detect_precision: ">= 0.44"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
