# Classifier data: sticker 2 (2), blue infantry, 5.0 m +- 1.20 m, spin 2.0 rad/s,
# exposure 2.0 ms x gain 1.5. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n2_blue
seed: 16
duration: 2.0
enemy:
  type: infantry
  color: blue
  number: 2
  position: [5.0, 0.15]
  spin: {kind: constant, rate: 2.0}
  translation: {kind: strafe, axis: [1, 0], amplitude: 1.20, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 2.0
  gain: 1.5
  read_noise: 4.0
