# The realistic plant of the match family (scenarios/match/): every factor of issue 13 on,
# at the magnitudes of docs/match.md (rules figures where the rules give one, otherwise
# labelled engineering estimates). `aimloop budget` turns each off in turn (sim/budget/).
# The ideal plant (base.yaml alone) stays the default for unit-level scenarios.
extends: base.yaml
name: match_plant

shooter:
  trigger_jitter_ms: 3                 # estimate: friction wheels and the feeder's timing
  speed_drop_per_shot: 0.3             # m/s, estimate
  speed_recovery_s: 0.05               # s, estimate
  dispersion_growth_mrad_per_100: 0.05 # estimate
  barrel_wear_shots: 2000              # a barrel used for a season's training
  heat: {limit: 120, cooling_per_s: 30, per_shot: 10}  # infantry level 10, cooling priority
                                       # (docs/match-launcher.md: unverified transcription)
  tracer: {enabled: true}              # UV-lit fluorescent projectiles in our own camera's
                                       # view (radiance 0.08 x a bar's, an estimate)
armor_sensor:
  min_normal_speed: 10                 # m/s, estimate (the manual's table to check)
  ricochet_incidence_deg: 65           # estimate
  min_hit_interval_ms: 50              # rules: one hit per module per 50 ms
mechanics:
  torque_ripple: 0.03
  recoil_impulse: 0.003                # N·m·s: 0.08 N·s of projectile momentum, 4 cm lever
  vibration_torque: 0.1                # N·m at 30 Hz
  drive_resonance_hz: 40               # estimate: direct drive on a carbon frame
  backlash_mrad: 1                     # estimate: bearing and coupling play
calibration_error:                     # a careful team (docs/match-calibration.md); the
                                       # intrinsics errors stay off: their remap makes a run
                                       # 5x slower (docs/match.md)
  camera_barrel_mrad: {std: 1.5}
  imu_camera_offset_ms: {std: 0.3}
  muzzle_speed_bias: {std: 0.5}
link:
  compute_jitter_ms: 0.5
camera:
  jitter_ms: 0.2
  drop_rate: 0.01
