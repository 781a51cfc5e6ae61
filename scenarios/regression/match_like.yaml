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

# Expectations (inproc, spinning_robot), measured 2026-12-18 with every waypoint a stop
# (braking and speeding up at the 4 m/s^2 grip limit), seeds 1-5 (seed 1 is the test):
#   hit_rate 0.50 0.55 0.52 0.57 0.40 of 22/22/21/23/20 shots (oracle 150/150 = 1.00, oracle_causal 75/130 = 0.58)
#   aim_error_rms 40.1 41.3 40.3 40.8 40.7 mrad; track_pos_rms 24.6 24.7 24.7 24.3 23.4 mm
#   detect_recall 0.728-0.735; attitude_rms max 0.207 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.30"
  aim_error_rms_mrad: "<= 51.6"
  track_pos_rms_mm: "<= 30.8"
  detect_recall: ">= 0.68"
  attitude_rms_deg: "<= 0.31"
  clock_map_error_max_us: "<= 130"
