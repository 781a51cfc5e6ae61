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
#   hit_rate 0.67 0.73 0.69 0.74 0.79 of 15/15/16/19/14 shots (oracle 145/145 = 1.00, oracle_causal 95/125 = 0.76)
#   aim_error_rms 49.0 48.3 49.8 48.8 48.5 mrad; track_pos_rms 12.9 14.9 12.6 13.1 13.1 mm
#   detect_recall 0.726-0.731; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.56"
  aim_error_rms_mrad: "<= 62.3"
  track_pos_rms_mm: "<= 18.7"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
