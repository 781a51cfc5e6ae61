# Classifier data: sticker 5 (5), blue infantry, 2.0 m +- 0.70 m, spin 1.0 rad/s,
# exposure 2.0 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n5_blue
seed: 22
duration: 2.0
enemy:
  type: infantry
  color: blue
  number: 5
  position: [2.0, 0.15]
  spin: {kind: constant, rate: 1.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 0.70, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 2.0
  gain: 1.0
  read_noise: 4.0
