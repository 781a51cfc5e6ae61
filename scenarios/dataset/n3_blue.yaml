# Classifier data: sticker 3 (3), blue infantry, 7.0 m +- 1.20 m, spin 5.0 rad/s,
# exposure 6.0 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n3_blue
seed: 18
duration: 2.0
enemy:
  type: infantry
  color: blue
  number: 3
  position: [7.0, 0.15]
  spin: {kind: constant, rate: 5.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.20, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 6.0
  gain: 1.0
  read_noise: 2.0
