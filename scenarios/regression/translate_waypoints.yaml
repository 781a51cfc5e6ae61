# Non-spinning infantry driving a zig-zag of waypoints at 1.5 m/s, 3-5 m away.
extends: ../base.yaml
name: translate_waypoints
duration: 3.0
enemy:
  position: [3.0, -0.8]
  spin: {kind: constant, rate: 0.0}
  translation:
    kind: waypoints
    waypoints: [[4.0, 0.2], [4.5, -0.6], [3.5, 0.8]]
    speed: 1.5             # m/s

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-18 with every waypoint a stop (braking and speeding up at the 4 m/s^2 grip
# limit), seeds 1-5 (seed 1 is the test):
#   hit_rate 0.81 0.77 0.81 0.81 0.85 of 26 shots each (oracle 130/130 = 1.00, oracle_causal 93/135 = 0.69)
#   aim_error_rms 46.0 46.3 46.1 46.1 46.4 mrad; track_pos_rms 12.0 11.0 11.7 10.2 11.2 mm
#   detect_recall 0.561-0.561; detect_precision 1.000-1.000
#   attitude_rms max 0.210 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.66"
  aim_error_rms_mrad: "<= 58.1"
  track_pos_rms_mm: "<= 15.1"
  detect_recall: ">= 0.51"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
