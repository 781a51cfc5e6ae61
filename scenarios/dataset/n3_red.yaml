# Classifier data: sticker 3 (3), red infantry, 6.0 m +- 1.20 m, spin 2.0 rad/s,
# exposure 2.0 ms x gain 2.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n3_red
seed: 17
duration: 2.0
enemy:
  type: infantry
  color: red
  number: 3
  position: [6.0, -0.15]
  spin: {kind: constant, rate: 2.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.20, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 2.0
  gain: 2.0
  read_noise: 2.0
