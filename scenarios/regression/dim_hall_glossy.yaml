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
# Measured 2026-12-16, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 0.84 0.95 0.88 of 18/18/19/19/16 shots
#   aim_error_rms 48.2 48.0 34.0 50.9 53.8 mrad; track_pos_rms 88.7 82.9 85.2 83.9 94.5 mm
#   detect_recall 0.724 0.724 0.726 0.724 0.714; detect_precision 0.674-0.684
#   attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Precision 0.67-0.68: the detector still takes some floor reflections for plates (the old one
# took every one, 0.50), but no seed follows a reflection now (seed 4: 0.95, was 0.00). The
# precision bound (worst - 0.05) stays so that more false plates fail.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.74"
  aim_error_rms_mrad: "<= 67.3"
  track_pos_rms_mm: "<= 118.2"
  detect_recall: ">= 0.66"
  detect_precision: ">= 0.62"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
