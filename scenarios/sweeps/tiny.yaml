# The smallest useful sweep base, for tests and for trying sweep options quickly: a short
# run with a small camera (not realistic; use spin_distance.yaml for figures).
extends: spin_distance.yaml
name: sweep_tiny
duration: 0.5          # s
enemy:
  position: [2.5, 0.0] # m: close enough for the small camera to see the light bars
camera:
  width: 320
  height: 256
