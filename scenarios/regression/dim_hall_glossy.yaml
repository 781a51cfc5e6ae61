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
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 16/18/18/17/17 shots
#   aim_error_rms 41.1 43.2 40.6 42.3 42.3 mrad; track_pos_rms 19.1 20.1 18.3 19.1 19.1 mm
#   detect_recall 0.714 0.711 0.712 0.714 0.709; detect_precision 0.887-0.914
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Precision 0.67-0.68: the detector still takes some floor reflections for plates (the old one
# took every one, 0.50), but no seed follows a reflection now (seed 4: 0.95, was 0.00). The
# precision bound (worst - 0.05) stays so that more false plates fail.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 54.0"
  track_pos_rms_mm: "<= 25.1"
  detect_recall: ">= 0.65"
  detect_precision: ">= 0.83"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
