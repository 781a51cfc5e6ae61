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

# Expectations (default variant: inproc, spinning_robot). Measured, seeds 1-5 (seed 1 is the test):
#   hit_rate 1.00 1.00 0.72 1.00 0.97 of 37/36/36/36/36 shots
#   aim_error_rms 48.7 47.8 36.3 46.9 50.6 mrad; track_pos_rms 16.6 15.7 16.5 15.7 22.3 mm
#   detect_recall min 0.735; attitude_rms max 0.207 deg; clock_map_error max 422.4 us
# Bounds: the worst seed with margins (hit_rate -0.10, aim and track error x1.25, detect_recall
# -0.05, attitude and clock error x1.5): a change to the loop that
# only perturbs it (as a seed does) passes; one that degrades it fails.
expect:
  hit_rate: ">= 0.62"
  aim_error_rms_mrad: "<= 63.3"
  track_pos_rms_mm: "<= 27.9"
  detect_recall: ">= 0.68"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 634"
