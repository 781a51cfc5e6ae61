# Lights that look like bars: LED strips in the enemy's colour on the field elements behind
# and beside the enemy (two long horizontal barrier strips, one short upright strip) and a
# screen at the field side; dim hall. Infantry spinning at 5 rad/s, 4.0 m away.
extends: ../base.yaml
name: distractor_lights
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
arena:
  lighting: dim_hall
  led_strips:
    - {position: [5.5, 1.3, 0.12], yaw: 3.1416, length: 1.2}
    - {position: [5.5, -1.3, 0.12], yaw: 3.1416, length: 1.2}
    - {position: [4.6, -1.2, 0.30], yaw: 3.1416, vertical: true, length: 0.08, width: 0.012}
  screen: {enabled: true, position: [7.0, -2.5, 1.2], yaw: 3.1416, size: [1.6, 0.9]}
