# Classifier data: sticker 2 (2), red infantry, 4.5 m +- 1.20 m, spin 4.0 rad/s,
# exposure 4.0 ms x gain 1.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n2_red
seed: 15
duration: 2.0
enemy:
  type: infantry
  color: red
  number: 2
  position: [4.5, -0.15]
  spin: {kind: constant, rate: 4.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.20, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 4.0
  gain: 1.0
  read_noise: 4.0
