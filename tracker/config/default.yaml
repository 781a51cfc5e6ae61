# armor_tracker default configuration. Every key is optional: a missing key keeps the
# built-in default shown here. Units: SI unless the key says otherwise (_deg, _ms, _px).
# Unknown keys and out-of-range values are errors naming the key.

enemy_color: red          # red | blue; on the robot the referee status message sets it

# Camera calibration (pinhole + OpenCV distortion k1, k2, p1, p2, k3). Calibrate your
# camera (e.g. OpenCV's calibration tool) and put the result here. The simulator replaces
# this section with its camera model's exact calibration.
camera:
  width: 1280
  height: 1024
  fx: 1406.8              # px
  fy: 1406.8              # px
  cx: 639.5               # px
  cy: 511.5               # px
  distortion: [0.0, 0.0, 0.0, 0.0, 0.0]

# Camera mounting on the pitch link: C_c^b = nominal axis permutation (camera z along the
# barrel) times a small Z-X-Y rotation; translation = camera origin in the b-frame.
extrinsics:
  mount_zxy_deg: [0.0, 0.0, 0.0]
  translation: [0.08, 0.0, 0.05]   # m

detector:
  brightness_threshold: 80         # DN: a lit pixel's measure (max(B,R), grey and green suppressed) is above it ...
  lit_margin_dn: 60                # ... and this far above the local background
  core_level: 0.5                  # a lit blob is cut at this height between background and peak
  core_tip_level: 0.65             # ... and each piece again at this height of its own peak: its core
  min_area_px: 6.0
  min_length_px: 4.0
  min_aspect_ratio: 1.6            # bar length / width
  max_aspect_ratio: 25.0
  max_tilt_deg: 40.0               # bar axis from the image vertical
  min_color_contrast: 0.15         # |B - R| / (B + R) of a bar's lit pixels, else of its glow
  glow_margin_dn: 8                # DN: the glow is dimmer than lit, this far above the background
  color_pixel_fraction: 0.5
  saturated_core_ratio: 0.4        # ends on the middle channel once it reaches 0.4 of the brightest
  refine_subpixel: true
  min_length_ratio: 0.6            # shorter / longer bar of a pair
  min_peak_ratio: 0.6              # dimmer / brighter bar's peak of a pair
  max_angle_diff_deg: 12.0
  max_center_line_deviation_deg: 30.0  # true plates < 26 (p99); a bar and a floor glow: 35
  min_small_center_ratio: 1.0      # bar-centre distance / bar length: small armor range
  max_small_center_ratio: 3.2
  max_large_center_ratio: 5.5      # large armor up to this

pnp:
  method: ippe                     # ippe | p3p | ap3p | iterative

attitude:                          # IMU attitude EKF (BMI088 defaults)
  gyro_noise_density: 2.44e-4      # rad/s/sqrt(Hz)
  gyro_bias_random_walk: 2.0e-5    # rad/s^2/sqrt(Hz)
  gyro_turn_on_bias_std: 0.001     # rad/s: what the MCU's boot calibration leaves (raw gyro: 0.0175)
  accel_noise_density: 1.5e-3      # m/s^2/sqrt(Hz)
  accel_extra_std: 0.05            # m/s^2, unmodelled vibration
  gravity: 9.81
  initial_tilt_std: 0.1745         # rad
  max_yaw_std: 3.14159             # rad
  accel_gate_chi2: 11.34           # 3 dof, 99 %: larger residuals skip the accel update
  max_dt_s: 0.05                   # s: a larger gap between samples re-initialises

pose_history:
  capacity_s: 1.0
  camera_clock_offset_ms: 0.0      # camera clock minus IMU clock, if known
  max_extrapolation_ms: 0.0

# Plate pose (docs/estimation.md): position and yaw fitted to the keypoints at the plates'
# known pitch, with the fit's covariance as the filters' measurement noise.
plate_pose:
  known_pitch: true                # false: the free PnP pose, noise from measurement_noise
  pitch_deg: 15.0                  # robots' plates: outward normal this far above horizontal
  outpost_pitch_deg: -15.0         # the outpost's (classifier class outpost)
  keypoint_noise_px: 1.0           # keypoint std the pose covariance assumes

measurement_noise:                 # seed eq. (16)-(21); used with plate_pose.known_pitch false
  depth_noise_per_m: 0.003         # sigma_z = k * z^2
  angle_noise_rad: 3.6e-4          # sigma_alpha = sigma_beta

# Number classifier (docs/classifier.md): a small CNN on the sticker between the bars, run
# through OpenCV dnn. Plates it calls negative (lamps, screens, bars of two plates) or scores
# below min_score are dropped; the class picks the target and the spinning-robot model.
classifier:
  enabled: true
  model: ""                        # ONNX file, relative to this file; "": the shipped
                                   # models/number_classifier.onnx (installed: share/armor_tracker)
  min_score: 0.5                   # best class probability below it: unsure, dropped
  priority: [1, 3, 4, 5, sentry, 2, outpost, base]   # most wanted first; unlisted: never aimed at
  select_model: true               # outpost -> 3 armors, large 3/4/5 (balance) -> 2, others 4
  model_switch_frames: 5           # frames a class must lead before the model changes
  # Plate size per class (a robot's plates are all small or all large; the bars' spacing
  # tells only on a plate facing us). Classes in neither list are large once
  # large_after_frames frames have shown one of theirs large (3-5: infantry or balance).
  large_classes: [1]               # hero
  small_classes: [sentry, 2, outpost]
  large_after_frames: 3

estimator: spinning_robot          # spinning_robot | armor_cv

armor_cv:                          # the seed's 6-state constant-velocity filter
  accel_noise_x: 3.0               # m/s^2
  accel_noise_y: 3.0
  accel_noise_z: 1.0
  initial_position_std: 0.1        # m
  initial_velocity_std: 2.0        # m/s
  switch_chi2: 16.27               # 3 dof, 99.9 %: above it the target switched (reset)

spinning_robot:                    # whole-robot model: centre, velocity, yaw, yaw rate, r1, r2, dz, spin accel
  armor_count: 4                   # 4 infantry/hero, 2 balance, 3 outpost
  initial_radius: 0.25
  min_radius: 0.15
  max_radius: 0.40
  max_dz: 0.15
  max_yaw_rate: 40.0
  accel_noise_xy: 3.0
  accel_noise_z: 0.5
  yaw_accel_noise: 3.0
  yaw_accel_noise_max: 30.0
  nis_smoothing: 0.1
  yaw_jerk_noise: 15.0             # rad/s^3/sqrt(Hz): drives the spin-acceleration state (0: off)
  yaw_accel_time_constant: 0.5     # s, the spin acceleration decays towards zero (Singer model)
  max_yaw_accel: 60.0              # rad/s^2
  initial_yaw_accel_std: 10.0      # rad/s^2
  accel_jerk_noise_xy: 5.0         # m/s^3/sqrt(Hz): drives the centre-acceleration state (0: off)
  accel_time_constant: 0.5         # s, the centre's acceleration decays towards zero
  initial_accel_std_xy: 2.0        # m/s^2
  max_accel_xy: 8.0                # m/s^2
  lead_min_speed: 0.3              # m/s: the aim leads with the acceleration along the path above it
  radius_noise: 1.0e-3
  dz_noise: 1.0e-3
  yaw_measurement_std: 0.15        # rad: PnP plate yaw is noisy
  initial_velocity_std: 2.0
  initial_yaw_rate_std: 10.0
  initial_radius_std: 0.08
  initial_dz_std: 0.05
  gate_chi2: 18.47
  reopen_velocity_std: 1.5         # m/s: after 2 frames without a fused plate (a turn, a stop)
  max_inconsistent_frames: 5
  max_gap: 0.5                     # s

ballistics:                        # 17 mm projectile
  muzzle_speed: 23.0               # m/s
  drag_coefficient: 0.019          # 1/m
  gravity: 9.81
  muzzle_offset: [0.12, 0.0, 0.0]  # m, muzzle from the gimbal pivot (b-frame)
  integration_step: 2.0e-2         # s, RK4: misses the target by 9 um at 5 ms, 20 ms and 40 ms alike
  max_range: 20.0                  # m
  max_flight_time: 3.0             # s
  min_pitch: -0.7                  # rad
  max_pitch: 0.7

aim:                               # prediction, armor choice, fire control
  compute_latency_ms: 2.0          # frame delivery to command sent: the tracker's own time
                                   # (capture to delivery is measured from each frame's stamps)
  command_latency_ms: 2.0          # command sent to the gimbal acting on it
  shot_delay_ms: 10.0              # shooter's trigger to muzzle exit (loader and friction
                                   # wheels): fire is decided for the barrel at that moment
  feedforward_dt: 0.01             # s
  switch_hysteresis: 0.17          # rad: a new armor must face us this much better
  max_facing_angle: 0.785          # rad: no fire at plates turned further away
  fire_margin: 0.02                # m kept inside each plate edge
  small_plate_width: 0.140         # m
  small_plate_height: 0.125
  large_plate_width: 0.230
  large_plate_height: 0.127

state_machine:
  detections_to_track: 3
  lost_timeout: 0.3                # s
  max_missed_frames: 30
