// The tracker configuration a simulated robot runs with: the tracker's config file, then
// what calibrating the simulated robot would give (camera K and distortion, nominal camera
// offset, muzzle speed) and the match's facts (enemy color, armor count), then the
// scenario's own `tracker:` overrides.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/world/scenario.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace sim {

// The simulated robot's calibration and match facts as tracker config keys.
YAML::Node simulatedRobotConfig(const Scenario& scenario);

// The whole configuration as one YAML tree (for a tracker running as its own process).
// `config_path` empty: tracker/config/default.yaml.
YAML::Node trackerConfigYaml(const Scenario& scenario, const std::string& config_path);

// The same, loaded; errors name the file (config file or scenario) and key path.
tracker::TrackerConfig trackerConfigFor(const Scenario& scenario, const std::string& config_path);

}  // namespace sim
