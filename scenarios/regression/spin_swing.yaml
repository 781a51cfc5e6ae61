# Spin rate swinging between 2 and 10 rad/s (period 2 s) at 4 m.
extends: ../base.yaml
name: spin_swing
duration: 4.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: sinusoidal, rate: 6.0, amplitude: 4.0, period: 2.0}

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.85 0.64 0.73 0.72 0.72 of 26/25/26/25/25 shots (oracle 145/145 = 1.00, oracle_causal 137/140 = 0.98)
#   aim_error_rms 34.4 36.0 31.7 36.1 31.0 mrad; track_pos_rms 42.6 43.1 44.6 42.0 46.1 mm
#   detect_recall 0.717-0.721; attitude_rms max 0.209 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.54"
  aim_error_rms_mrad: "<= 45.2"
  track_pos_rms_mm: "<= 57.7"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
