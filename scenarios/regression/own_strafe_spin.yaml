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
# Measured 2026-12-23, seeds 1-5 (seed 1 is the test), with the known-pitch plate pose, the
# spin-acceleration state and the calibrated gyro's bias prior (attitude.gyro_turn_on_bias_std
# 0.001 rad/s; with the raw sensor's 0.0175: hit_rate 0.75 0.58 0.74 0.76 0.62, attitude_rms
# 6.1-7.0 deg, track_pos_rms 314-333 mm):
#   hit_rate 1.00 1.00 1.00 1.00 1.00 of 19/19/19/18/19 shots
#   aim_error_rms 46.7 45.3 46.0 46.6 46.8 mrad; track_pos_rms 28.0 26.0 22.4 22.7 23.9 mm
#   detect_recall 0.724-0.729; attitude_rms 1.40 1.42 1.27 1.27 1.27 deg; clock_map_error
#   max 86.6 us
#   on main 6b15374 without the chassis velocity (--set chassis.odometry.rate=0), seeds
#   1-2: hit_rate 0.53 0.53, track_pos_rms 276 270 mm
# On 8926a60 (before the known-pitch pose), seeds 1-5: hit_rate 0.47 0.68 0.80 0.36 0.50,
# track_pos_rms 105 106 93 120 106 mm with the chassis velocity; 0.38 0.47 0.56 0.24 0.59 and
# 281 272 171 370 248 mm without (main's binary).
# Oracle (--tracker oracle): 1.00 of 19 shots on every seed (before its fix: 0.22-0.28).
# With the raw gyro's prior the attitude filter turned our acceleration (up to 4.9 m/s^2),
# which the accelerometer reads as tilt, into a gyro bias and was ~6 deg off; the MCU
# calibrates its gyro at boot, and with a prior to match the tilt stays within 1.4 deg RMS
# (docs/own-motion.md "Limits"). The tracker is now at 0.99 of the oracle (92/93 on seeds 1-5).
# Bounds: the worst seed with margins (docs/regression.md).
expect:
  hit_rate: ">= 0.90"
  aim_error_rms_mrad: "<= 58.5"
  track_pos_rms_mm: "<= 35.1"
  detect_recall: ">= 0.67"
  attitude_rms_deg: "<= 2.14"
  clock_map_error_max_us: "<= 130"
