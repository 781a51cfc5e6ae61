# Classifier data: sticker 1 (1), blue hero, 3.5 m +- 1.20 m, spin 4.0 rad/s,
# exposure 3.0 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n1_blue
seed: 14
duration: 2.0
enemy:
  type: hero
  color: blue
  number: 1
  position: [3.5, 0.15]
  spin: {kind: constant, rate: 4.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.20, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 3.0
  gain: 1.0
  read_noise: 3.0
