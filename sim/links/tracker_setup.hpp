// The tracker configuration a simulated robot runs with: the tracker's config file, then
// what calibrating the simulated robot would give (camera K and distortion, nominal camera
// offset, muzzle speed) and the match's armor count, then the scenario's own `tracker:`
// overrides. The enemy color is no config here: the simulated MCU's status message gives it,
// as on the robot.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/world/scenario.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace sim {

// One YAML tree, the source of both: `yaml` is what a tracker running as its own process
// reads as its config file, `config` the same loaded (what the in-process tracker runs).
struct TrackerSetup {
  YAML::Node yaml;
  tracker::TrackerConfig config;
};

// The simulated robot's calibration and match facts as tracker config keys.
YAML::Node simulatedRobotConfig(const Scenario& scenario);

// `config_path` empty: tracker/config/default.yaml. Errors name the file (config file or
// scenario) and key path.
TrackerSetup trackerSetupFor(const Scenario& scenario, const std::string& config_path);

// trackerSetupFor(...).config.
tracker::TrackerConfig trackerConfigFor(const Scenario& scenario, const std::string& config_path);

}  // namespace sim
