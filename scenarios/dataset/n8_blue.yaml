# Classifier data: sticker 8 (base-large), blue balance, 6.0 m +- 1.20 m, spin 3.0 rad/s,
# exposure 2.0 ms x gain 2.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n8_blue
seed: 28
duration: 2.0
enemy:
  type: balance
  color: blue
  number: 8
  position: [6.0, 0.15]
  spin: {kind: constant, rate: 3.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.20, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 2.0
  gain: 2.0
  read_noise: 4.0
