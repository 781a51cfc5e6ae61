# Classifier data: sticker 6 (outpost), blue outpost, 3.0 m +- 1.05 m, spin 3.5 rad/s,
# exposure 1.0 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n6_blue
seed: 24
duration: 2.0
enemy:
  type: outpost
  color: blue
  number: 6
  position: [3.0, 0.15]
  spin: {kind: constant, rate: 3.5}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.05, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 1.0
  gain: 1.0
  read_noise: 2.0
