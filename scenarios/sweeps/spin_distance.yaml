# Sweep base: a spinning infantry, standing still, straight ahead of us. The sweep sets
# the spin rate and the distance, e.g. (docs/sweeps.md):
#   aimloop sweep scenarios/sweeps/spin_distance.yaml --grid enemy.spin.rate=0:12:2 \
#     --grid enemy.position=[2,0],[3,0],[4,0],[5,0],[6,0],[7,0],[8,0] \
#     --compare tracker.estimator=armor_cv,spinning_robot --oracle --repeats 2 --out out/sweep
extends: ../base.yaml
name: spin_distance
duration: 3.0          # s: long enough for the filters to settle and ~25 shots
enemy:
  position: [4.0, 0.0] # m
  spin:
    kind: constant
    rate: 5.0          # rad/s
