# Nominal intrinsics for real frames that ship without a calibration (irmv, rm_auto_aim_docs,
# neurons_rgb, koala): an assumption, not a measurement. RoboMaster armor cameras are mostly
# 1/1.8" industrial sensors (7.2 mm x 5.4 mm active area) behind 6-8 mm lenses; 8 mm is
# assumed. Every image gets f = 8 / 7.2 * width px, square pixels, principal point at the
# centre, no distortion (docs/realism.md "Calibrations").
nominal:
  focal_mm: 8.0
  sensor_width_mm: 7.2
