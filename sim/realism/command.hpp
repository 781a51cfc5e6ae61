// `aimloop realism`: the simulator's pictures of labelled real plates against the real ones
// (docs/realism.md). Returns the exit status; bad input throws tracker::ConfigError (2).
#pragma once

#include <string>
#include <vector>

namespace sim {

struct RealismCommandArgs {
  // One entry per data set; --format, --calib and --exposure-ms may be given once for all.
  std::vector<std::string> real;      // image folders
  std::vector<std::string> labels;    // label folders
  std::vector<std::string> names;     // set names in the report (default: the label folder's)
  std::vector<std::string> formats;   // sjtu4pt | pylabel
  std::vector<std::string> calibs;    // calibration YAML files
  std::vector<double> exposure_ms;    // camera.exposure_ms of the render (default: scenario's)
  std::vector<std::string> lighting;  // arena.lighting of the render (once, or per set)
  std::vector<std::string> sets;      // scenario overrides, e.g. camera.sensor.led_radiance=12
  std::string scenario = "scenarios/base.yaml";
  std::string tracker_config;  // for the detector's brightness threshold; "" = default.yaml
  std::string out;
  int egl_device = -1;
  bool quiet = false;
};

int realismCommand(const RealismCommandArgs& args);

}  // namespace sim
