# Classifier data: sticker 8 (base-large), red balance, 1.8 m +- 0.63 m, spin 6.0 rad/s,
# exposure 1.5 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n8_red
seed: 27
duration: 2.0
enemy:
  type: balance
  color: red
  number: 8
  position: [1.8, -0.15]
  spin: {kind: constant, rate: 6.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 0.63, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 1.5
  gain: 1.0
  read_noise: 4.0
