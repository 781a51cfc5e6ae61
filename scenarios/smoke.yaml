# Smoke test: an infantry spinning at 5 rad/s and strafing 3-4 m in front of us.
extends: base.yaml
name: smoke
duration: 3.0
enemy:
  position: [3.5, 0.0]
  spin:
    kind: constant
    rate: 5.0          # rad/s
  translation:
    kind: strafe
    axis: [0.0, 1.0]   # sideways as seen from our robot
    amplitude: 0.5     # m
    period: 2.0        # s
