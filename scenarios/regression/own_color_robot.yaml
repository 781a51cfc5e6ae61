# A robot of our own colour (lit plates, sticker 4) standing 3.1 m away beside the line of
# sight; the tracker must ignore it and track the enemy, an infantry spinning at 4 rad/s
# 4.5 m away. Dim hall.
extends: ../base.yaml
name: own_color_robot
duration: 3.0
enemy:
  position: [4.5, 0.3]
  spin: {kind: constant, rate: 4.0}
arena:
  lighting: dim_hall
  own_color_robot: {enabled: true, position: [3.0, -0.9], yaw: 0.4, number: 4}
