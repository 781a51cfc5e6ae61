# The PC's clock runs 123 s ahead of the MCU's and 150 ppm slow against it, over a jittery
# USB serial link (0.5 ms half-normal per sync message): the tracker must find the mapping
# from its sync exchanges alone. Infantry at 4 m spinning at 5 rad/s, 6 s so that the drift
# fit (after 2 s of exchanges) takes over.
extends: ../base.yaml
name: clock_drift
duration: 6.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: constant, rate: 5.0}
host_clock:
  offset_ms: 123456.789
  drift_ppm: -150.0
link:
  serial_jitter_ms: 0.5
