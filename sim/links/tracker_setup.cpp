#include "sim/links/tracker_setup.hpp"

#include "sim/sensors/camera_model.hpp"
#include "tracker/core/strict_yaml.hpp"

namespace sim {

namespace {

std::string configPathOrDefault(const std::string& path) {
  return path.empty() ? tracker::defaultTrackerConfigPath() : path;
}

YAML::Node sequence(const double* values, int n) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (int i = 0; i < n; ++i) seq.push_back(values[i]);
  return seq;
}

}  // namespace

YAML::Node simulatedRobotConfig(const Scenario& scenario) {
  const tracker::CameraCalibration cal = CameraModel(scenario.camera).calibration();
  YAML::Node node;
  node["camera"]["width"] = cal.width;
  node["camera"]["height"] = cal.height;
  node["camera"]["fx"] = cal.K(0, 0);
  node["camera"]["fy"] = cal.K(1, 1);
  node["camera"]["cx"] = cal.K(0, 2);
  node["camera"]["cy"] = cal.K(1, 2);
  node["camera"]["distortion"] = sequence(cal.dist.data(), 5);
  // The nominal mounting only: a mounting error stays unknown to the tracker.
  node["extrinsics"]["translation"] = sequence(scenario.camera.offset.data(), 3);
  node["ballistics"]["muzzle_speed"] = scenario.shooter.speed;
  node["spinning_robot"]["armor_count"] = armorCount(scenario.enemy.type);
  return node;
}

TrackerSetup trackerSetupFor(const Scenario& scenario, const std::string& config_path) {
  const std::string path = configPathOrDefault(config_path);
  const YAML::Node file = tracker::loadYamlFile(path);
  const bool overrides = scenario.tracker.IsDefined() && !scenario.tracker.IsNull();
  // The layers a person wrote are checked on their own first, so an error names its file.
  tracker::TrackerConfig check;
  tracker::applyTrackerConfig(file, path, check);
  if (overrides) tracker::applyTrackerConfig(scenario.tracker, scenario.file, check, "tracker");

  TrackerSetup setup;
  setup.yaml = tracker::mergeYaml(file, simulatedRobotConfig(scenario));
  if (overrides) setup.yaml = tracker::mergeYaml(setup.yaml, scenario.tracker);
  tracker::applyTrackerConfig(setup.yaml, path + " + " + scenario.file, setup.config);
  return setup;
}

tracker::TrackerConfig trackerConfigFor(const Scenario& scenario, const std::string& config_path) {
  return trackerSetupFor(scenario, config_path).config;
}

}  // namespace sim
