# Our chassis strafes 0.5 m either side across the line of sight (2 s period: up to 1.6 m/s
# and 4.9 m/s^2) while the enemy (4 m) spins at 5 rad/s. Every shot inherits our velocity;
# the tracker gets it from the MCU's odometry (chassis.odometry, base defaults: 200 Hz,
# 0.02 m/s noise) and the oracle from the truth (docs/own-motion.md).
extends: ../base.yaml
name: own_strafe_spin
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
chassis:
  translation: {kind: strafe, axis: [0, 1], amplitude: 0.5, period: 2.0}

# Expectations (default variant: inproc, spinning_robot; realistic camera, the new detector).
# Measured 2026-12-17, seeds 1-5 (seed 1 is the test), with the known-pitch plate pose and
# the spin-acceleration state:
#   hit_rate 0.75 0.58 0.74 0.76 0.62 of 16/19/19/17/16 shots
#   aim_error_rms 47.1 49.0 48.0 48.1 86.1 mrad; track_pos_rms 332.8 325.4 318.3 314.3 317.3 mm
#   detect_recall 0.714-0.727; attitude_rms 6.49 6.24 6.14 6.12 6.96 deg; clock_map_error
#   max 86.6 us
#   without the chassis velocity (--set chassis.odometry.rate=0), seeds 1-2: hit_rate 0.53
#   0.53, track_pos_rms 276 270 mm
# On 8926a60 (before the known-pitch pose), seeds 1-5: hit_rate 0.47 0.68 0.80 0.36 0.50,
# track_pos_rms 105 106 93 120 106 mm with the chassis velocity; 0.38 0.47 0.56 0.24 0.59 and
# 281 272 171 370 248 mm without (main's binary).
# Oracle (--tracker oracle): 1.00 of 19 shots on every seed (before its fix: 0.22-0.28).
# The tracker is at ~0.7 of the oracle, not 0.9: its attitude filter takes our acceleration
# (up to 4.9 m/s^2) for a tilt of gravity and is ~6 deg off (0.2 deg on a still chassis),
# with or without this change (docs/own-motion.md "Limits"); the known-pitch pose, which
# leans on that attitude, then triples the track error. Bounds follow the rule regardless.
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.47"
  aim_error_rms_mrad: "<= 107.7"
  track_pos_rms_mm: "<= 416.1"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 10.4"
  clock_map_error_max_us: "<= 130"
