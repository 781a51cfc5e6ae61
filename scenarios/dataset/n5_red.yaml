# Classifier data: sticker 5 (5), red infantry, 3.5 m +- 1.20 m, spin 2.5 rad/s,
# exposure 3.0 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n5_red
seed: 21
duration: 2.0
enemy:
  type: infantry
  color: red
  number: 5
  position: [3.5, -0.15]
  spin: {kind: constant, rate: 2.5}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.20, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 3.0
  gain: 1.0
  read_noise: 4.0
