# Classifier data: sticker 6 (outpost), red outpost, 5.0 m +- 1.20 m, spin 1.0 rad/s,
# exposure 2.0 ms x gain 1.5. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n6_red
seed: 23
duration: 2.0
enemy:
  type: outpost
  color: red
  number: 6
  position: [5.0, -0.15]
  spin: {kind: constant, rate: 1.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.20, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 2.0
  gain: 1.5
  read_noise: 2.0
