# Classifier data: sticker 4 (4), red balance, 2.5 m +- 0.88 m, spin 5.0 rad/s,
# exposure 1.0 ms x gain 3.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n4_red
seed: 19
duration: 2.0
enemy:
  type: balance
  color: red
  number: 4
  position: [2.5, -0.15]
  spin: {kind: constant, rate: 5.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 0.88, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 1.0
  gain: 3.0
  read_noise: 3.0
