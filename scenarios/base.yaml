# Common settings of the regression suite and the sweeps: a realistic RoboMaster setup.
# Scenarios say `extends: base.yaml` and set only what they are about.
# Every key, unit, default and range: docs/scenario-format.md.
name: base
seed: 1
duration: 3.0          # s
physics_rate: 1000     # Hz

enemy:
  type: infantry
  color: red
  number: 3
  r1: 0.25             # m, armors 0 and 2
  r2: 0.20             # m, armors 1 and 3
  dz: 0.05             # m
  armor_height: 0.15   # m
  position: [4.0, 0.0] # m, world x, y
  yaw: 0.0

gimbal:
  pitch_min: -0.35     # rad
  pitch_max: 0.60      # rad
  pivot_height: 0.40   # m

camera:
  model: realistic     # HDR light bars, bloom, Bayer sensor (docs/camera-model.md); simple: the
                       # earlier model, for unit-level tests (--set camera.model=simple)
  width: 1280
  height: 1024
  fovy_deg: 40.0
  fps: 100.0
  exposure_ms: 1.2     # ms; calibrated on real footage with the sensor defaults (docs/realism.md)
  read_noise: 2.0      # DN
  latency_ms: 3.0

imu:
  rate: 1000.0         # Hz
  latency_ms: 1.0

shooter:
  speed: 23.0          # m/s
  speed_std: 0.3       # m/s
  dispersion_mrad: 2.0
  max_rate: 10.0       # shots/s

arena:
  lighting: dim_hall   # flat | dim_hall | bright_hall (flat: the original look)
