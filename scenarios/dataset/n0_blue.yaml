# Classifier data: sticker 0 (sentry), blue infantry, 2.5 m +- 0.88 m, spin 1.5 rad/s,
# exposure 1.0 ms x gain 3.0. Open loop (aimloop dataset); no expectations.
extends: ../base.yaml
name: n0_blue
seed: 12
duration: 2.0
enemy:
  type: infantry
  color: blue
  number: 0
  position: [2.5, 0.15]
  spin: {kind: constant, rate: 1.5}
  translation: {kind: strafe, axis: [1, 0], amplitude: 0.88, period: 2.0}
camera:
  fps: 50.0
  exposure_ms: 1.0
  gain: 3.0
  read_noise: 2.0
