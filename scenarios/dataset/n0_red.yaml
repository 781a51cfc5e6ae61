# Classifier data: sticker 0 (sentry), red infantry, 2.0 m +- 0.70 m, spin 3.0 rad/s,
# exposure 2.0 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n0_red
seed: 11
duration: 2.0
enemy:
  type: infantry
  color: red
  number: 0
  position: [2.0, -0.15]
  spin: {kind: constant, rate: 3.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 0.70, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 2.0
  gain: 1.0
  read_noise: 2.0
