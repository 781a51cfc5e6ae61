# Classifier data: sticker 1 (1), red hero, 3.0 m +- 1.05 m, spin 1.5 rad/s,
# exposure 1.0 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n1_red
seed: 13
duration: 2.0
enemy:
  type: hero
  color: red
  number: 1
  position: [3.0, -0.15]
  spin: {kind: constant, rate: 1.5}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.05, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 1.0
  gain: 1.0
  read_noise: 3.0
