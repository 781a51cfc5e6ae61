# Spin rate swinging between 2 and 10 rad/s (period 2 s) at 4 m.
extends: ../base.yaml
name: spin_swing
duration: 4.0
enemy:
  position: [4.0, 0.0]
  spin: {kind: sinusoidal, rate: 6.0, amplitude: 4.0, period: 2.0}

# Expectations (inproc, spinning_robot), measured 2026-12-23, seeds 1-5 (seed 1 is the test):
#   hit_rate 0.96 1.00 1.00 0.93 0.96 of 27/27/27/27/26 shots (oracle 145/145 = 1.00, oracle_causal 131/135 = 0.97)
#   aim_error_rms 33.0 33.1 32.6 32.7 33.3 mrad; track_pos_rms 10.2 10.1 9.8 9.8 11.3 mm
#   detect_recall 0.717-0.722; attitude_rms max 0.208 deg; clock_map_error max 86.6 us
# Bounds: the worst seed with the margins of docs/regression.md.
expect:
  hit_rate: ">= 0.82"
  aim_error_rms_mrad: "<= 41.7"
  track_pos_rms_mm: "<= 14.1"
  detect_recall: ">= 0.66"
  attitude_rms_deg: "<= 0.32"
  clock_map_error_max_us: "<= 130"
