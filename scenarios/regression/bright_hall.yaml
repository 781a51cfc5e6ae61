# A brightly lit hall (a lab at normal exposure): grey surroundings, bright stickers;
# infantry spinning at 3 rad/s and strafing, 3.5 m away.
extends: ../base.yaml
name: bright_hall
duration: 3.0
enemy:
  position: [3.5, 0.0]
  spin: {kind: constant, rate: 3.0}
  translation: {kind: strafe, axis: [0.0, 1.0], amplitude: 0.4, period: 2.0}
arena:
  lighting: bright_hall
