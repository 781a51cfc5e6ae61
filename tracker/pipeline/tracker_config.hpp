// The tracker's whole configuration: one plain struct per stage, loaded strictly from YAML
// (tracker/config/default.yaml documents every key). Defaults live in the stages' Params
// structs; YAML only overrides them, so a partial file (or a scenario's `tracker:` section)
// applied on top of a loaded config changes just the keys it names.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "tracker/control/aim_controller.hpp"
#include "tracker/control/ballistics.hpp"
#include "tracker/control/track_state_machine.hpp"
#include "tracker/core/types.hpp"
#include "tracker/estimation/armor_cv_filter.hpp"
#include "tracker/estimation/attitude_ekf.hpp"
#include "tracker/estimation/camera_extrinsics.hpp"
#include "tracker/estimation/measurement_noise.hpp"
#include "tracker/estimation/pose_history.hpp"
#include "tracker/estimation/spinning_robot_filter.hpp"
#include "tracker/perception/armor_detector.hpp"
#include "tracker/perception/pnp_solver.hpp"

namespace tracker {

enum class EstimatorKind { ArmorCv, SpinningRobot };
const char* toString(EstimatorKind k);

struct TrackerConfig {
  Color enemy_color = Color::Red;  // until the MCU's first status message (Tracker::setEnemyColor)
  CameraCalibration camera;
  CameraExtrinsicsParams extrinsics;
  DetectorParams detector;
  PnpMethod pnp_method = PnpMethod::Ippe;
  AttitudeEkfParams attitude;
  PoseHistoryParams pose_history;
  MeasurementNoiseParams measurement_noise;
  EstimatorKind estimator = EstimatorKind::SpinningRobot;
  ArmorCvFilterParams armor_cv;
  SpinningRobotFilterParams spinning_robot;
  BallisticsParams ballistics;
  AimParams aim;
  TrackStateMachineParams state_machine;
};

// Reads `node` (a mapping, possibly partial) onto `config`; throws ConfigError naming
// `file`, the key path (under `key_prefix`, e.g. "tracker" inside a scenario) and the
// expectation on unknown keys or bad values.
void applyTrackerConfig(const YAML::Node& node, const std::string& file, TrackerConfig& config,
                        const std::string& key_prefix = "");

// Loads a whole config file over the built-in defaults.
TrackerConfig loadTrackerConfig(const std::string& path);

// The installed copy beside the running executable (../share/armor_tracker/default.yaml from
// its bin/) when it exists, else the repository's tracker/config/default.yaml when it exists
// (build trees, tools, tests), else the configured install prefix's copy.
std::string defaultTrackerConfigPath();

}  // namespace tracker
