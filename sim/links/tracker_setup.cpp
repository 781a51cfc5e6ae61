#include "sim/links/tracker_setup.hpp"

#include "sim/sensors/camera_model.hpp"
#include "sim/run/scenario_loader.hpp"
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
  node["enemy_color"] = tracker::toString(scenario.enemy.color);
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

YAML::Node trackerConfigYaml(const Scenario& scenario, const std::string& config_path) {
  const YAML::Node file = tracker::loadYamlFile(configPathOrDefault(config_path));
  const YAML::Node with_robot = mergeYaml(file, simulatedRobotConfig(scenario));
  return scenario.tracker.IsDefined() && !scenario.tracker.IsNull() ? mergeYaml(with_robot, scenario.tracker)
                                                                   : with_robot;
}

tracker::TrackerConfig trackerConfigFor(const Scenario& scenario, const std::string& config_path) {
  tracker::TrackerConfig config = tracker::loadTrackerConfig(configPathOrDefault(config_path));
  tracker::applyTrackerConfig(simulatedRobotConfig(scenario), "simulated robot calibration", config);
  tracker::applyTrackerConfig(scenario.tracker, scenario.file, config, "tracker");
  return config;
}

}  // namespace sim
