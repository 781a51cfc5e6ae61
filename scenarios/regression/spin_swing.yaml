# Spin rate swinging between 2 and 10 rad/s (period 2 s) at 4 m.
extends: ../base.yaml
name: spin_swing
duration: 4.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: sinusoidal, rate: 6.0, amplitude: 4.0, period: 2.0}

# Expectations (inproc, spinning_robot), measured 2026-12-17, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.96 0.96 0.96 0.93 0.92 of 27/26/27/27/26 shots (oracle 145/145 = 1.00, oracle_causal 131/135 = 0.97)
#   aim_error_rms 33.2 32.9 32.6 32.6 33.8 mrad; track_pos_rms 17.6 16.3 17.6 16.8 16.8 mm
#   detect_recall 0.704-0.709; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.82"
  aim_error_rms_mrad: "<= 42.3"
  track_pos_rms_mm: "<= 22.1"
  detect_recall: ">= 0.65"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
