# A match-like combination: the enemy spins 7 rad/s while driving waypoints at 1.5 m/s about
# 5 m away, and our chassis spins 3 rad/s under the gimbal.
extends: ../base.yaml
name: match_like
duration: 4.0
enemy:
  position: [5.0, -0.6]
  spin: {kind: constant, rate: 7.0}
  translation:
    kind: waypoints
    waypoints: [[5.5, 0.5], [4.8, -0.5], [5.2, 0.8]]
    speed: 1.5
chassis:
  spin: {kind: constant, rate: 3.0}

# Expectations (inproc, spinning_robot), measured 2026-12-23 with every waypoint a stop
# (braking and speeding up at the 4 m/s^2 grip limit), seeds 1-5 (seed 1 is the test):
#   hit_rate 0.71 0.76 0.60 0.63 0.63 of 21/21/20/19/19 shots (oracle 150/150 = 1.00, oracle_causal 75/130 = 0.58)
#   aim_error_rms 38.1 38.4 37.7 38.2 38.0 mrad; track_pos_rms 16.3 19.0 17.4 14.1 15.6 mm
#   detect_recall 0.726-0.732; attitude_rms max 0.207 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.50"
  aim_error_rms_mrad: "<= 48.1"
  track_pos_rms_mm: "<= 23.8"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
