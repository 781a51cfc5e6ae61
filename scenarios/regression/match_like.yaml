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

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.52 0.58 0.57 0.55 0.63 of 21/19/21/20/19 shots (oracle 155/155 = 1.00, oracle_causal 103/135 = 0.76)
#   aim_error_rms 52.9 52.9 53.9 53.5 52.9 mrad; track_pos_rms 27.8 32.5 29.3 27.7 29.2 mm
#   detect_recall 0.715-0.722; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.42"
  aim_error_rms_mrad: "<= 67.4"
  track_pos_rms_mm: "<= 40.7"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
