# Classifier data: sticker 4 (4), blue balance, 1.8 m +- 0.63 m, spin 2.5 rad/s,
# exposure 1.5 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n4_blue
seed: 20
duration: 2.0
enemy:
  type: balance
  color: blue
  number: 4
  position: [1.8, 0.15]
  spin: {kind: constant, rate: 2.5}
  translation: {kind: strafe, axis: [1, 0], amplitude: 0.63, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 1.5
  gain: 1.0
  read_noise: 3.0
