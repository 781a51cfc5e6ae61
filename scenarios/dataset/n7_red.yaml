# Classifier data: sticker 7 (base), red infantry, 7.0 m +- 1.20 m, spin 3.5 rad/s,
# exposure 6.0 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n7_red
seed: 25
duration: 2.0
enemy:
  type: infantry
  color: red
  number: 7
  position: [7.0, -0.15]
  spin: {kind: constant, rate: 3.5}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.20, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 6.0
  gain: 1.0
  read_noise: 3.0
