# A dark match hall with a polished floor that mirrors the light bars: infantry spinning at
# 5 rad/s, 4.0 m away. The bars' reflections on the floor sit below every plate.
extends: ../base.yaml
name: dim_hall_glossy
duration: 3.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
arena:
  lighting: dim_hall
  floor: {glossy: true, reflectance: 0.25}
