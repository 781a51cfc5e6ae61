// The tracker's whole configuration: one plain struct per stage, loaded strictly from YAML
// (tracker/config/default.yaml documents every key). Defaults live in the stages' Params
// structs; YAML only overrides them, so a partial file (or a scenario's `tracker:` section)
// applied on top of a loaded config changes just the keys it names.
#pragma once

#include <string>
#include <vector>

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
#include "tracker/perception/plate_size_memory.hpp"
#include "tracker/perception/pnp_solver.hpp"

namespace tracker {

enum class EstimatorKind { ArmorCv, SpinningRobot };
const char* toString(EstimatorKind k);

// The number classifier stage (tracker/perception/number_classifier.hpp, docs/classifier.md).
struct ClassifierConfig {
  bool enabled = true;
  std::string model;       // resolved path; empty: defaultNumberModelPath()
  double min_score = 0.5;  // below it a plate's class is unsure and the plate is dropped
  // Which robot to aim at when several are in view: classes, most wanted first; a class not
  // listed is never a target. Default: hero, infantry, sentry, engineer, outpost, base.
  std::vector<int> priority = {1, 3, 4, 5, 0, 2, 6, 7};
  // The target's class picks the spinning-robot model: outpost 3 armors, a large 3/4/5
  // (balance) 2, any other robot 4; base keeps spinning_robot.armor_count.
  bool select_model = true;
  int model_switch_frames = 5;  // frames in a row a class must lead before the model changes
  PlateSizeParams plate_size;   // each class's plate size (plate_size_memory.hpp)
};

// Plate pose from the keypoints (tracker/perception/known_pitch_pose.hpp).
struct PlatePoseConfig {
  bool known_pitch = true;          // fit position and yaw at the known plate pitch; false:
                                    // the free PnP pose with measurement_noise's model
  double pitch_rad = 0.2617993878;  // robots' plates: outward normal 15 deg above horizontal
  double outpost_pitch_rad = -0.2617993878;  // the outpost's (class outpost): 15 deg below
  double keypoint_noise_px = 1.0;            // keypoint std the pose covariance assumes
};

struct TrackerConfig {
  Color enemy_color = Color::Red;  // until the MCU's first status message (Tracker::setEnemyColor)
  CameraCalibration camera;
  CameraExtrinsicsParams extrinsics;
  DetectorParams detector;
  PnpMethod pnp_method = PnpMethod::Ippe;
  AttitudeEkfParams attitude;
  PoseHistoryParams pose_history;
  MeasurementNoiseParams measurement_noise;
  PlatePoseConfig plate_pose;
  EstimatorKind estimator = EstimatorKind::SpinningRobot;
  ArmorCvFilterParams armor_cv;
  SpinningRobotFilterParams spinning_robot;
  BallisticsParams ballistics;
  AimParams aim;
  TrackStateMachineParams state_machine;
  ClassifierConfig classifier;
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

// The shipped number classifier, found the same way: the installed copy beside the running
// executable (../share/armor_tracker/number_classifier.onnx), else the repository's
// models/number_classifier.onnx, else the configured install prefix's copy.
std::string defaultNumberModelPath();

// config.classifier.model, or the default when it is empty.
std::string numberModelPath(const TrackerConfig& config);

}  // namespace tracker
