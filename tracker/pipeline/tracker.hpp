// The production tracker's one entry point: IMU samples in, camera frames in, aim commands
// out. Single-threaded and deterministic: its outputs depend only on its inputs and their
// stamps (the per-stage timings in the diagnostics are measured, reported, never used).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "tracker/control/aim_controller.hpp"
#include "tracker/control/track_state_machine.hpp"
#include "tracker/estimation/attitude_ekf.hpp"
#include "tracker/estimation/camera_extrinsics.hpp"
#include "tracker/estimation/own_motion.hpp"
#include "tracker/estimation/pose_history.hpp"
#include "tracker/estimation/target_model.hpp"
#include "tracker/perception/armor_detector.hpp"
#include "tracker/perception/known_pitch_pose.hpp"
#include "tracker/perception/number_classifier.hpp"
#include "tracker/perception/plate_size_memory.hpp"
#include "tracker/perception/pnp_solver.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace tracker {

// An enemy-colored armor of this frame that PnP solved.
struct SolvedArmor {
  ArmorDetection detection;
  ArmorPose pose;                // camera frame
  ArmorMeasurement measurement;  // n-frame, what the estimator was given
};

struct StageTimesMs {
  double detect = 0, pnp = 0, filter = 0, aim = 0, total = 0;
};

// Everything the tracker saw and decided for one frame (for metrics, logs, video overlays).
struct FrameDiagnostics {
  int64_t t_capture_ns = 0;        // as given (camera clock)
  int64_t t_imu_ns = 0;            // the same instant on the IMU clock
  double delivery_latency_ms = 0;  // capture to delivery, measured from the two stamps
  bool attitude_valid = false;
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();  // at the frame
  // Every armor found, both colors, with its class; those the classifier called negative
  // or was unsure of are left out (classifier_rejected counts them).
  std::vector<ArmorDetection> detections;
  int classifier_rejected = 0;
  int target_number = -1;         // the class aimed at this frame (-1: none, or no classifier)
  int estimator_armor_count = 0;  // the spinning-robot model's armor count (0: other estimator)
  std::vector<SolvedArmor> targets;
  std::vector<PredictedArmor> predicted;  // the estimator's armors at the frame time
  bool estimator_initialized = false;
  bool estimator_reset = false;
  TrackState state = TrackState::Lost;
  std::optional<AimResult> aim;
  StageTimesMs timing_ms;
};

class Tracker {
 public:
  explicit Tracker(const TrackerConfig& config);

  void onImu(const ImuSample& sample);
  // Our chassis velocity (MCU wheel odometry); rotated into the n-frame with the attitude at
  // its stamp, so feed it after the IMU samples up to that stamp (TrackerFeeder does).
  void onChassisVelocity(const ChassisVelocitySample& sample);
  // Processes one frame captured (mid-exposure) at t_capture_ns on the camera clock and in
  // hand at t_delivery_ns on the IMU clock: the aim leads from delivery by the configured
  // compute and command latencies, so the camera's own latency is measured, not configured.
  // Returns no command when the attitude at capture is unknown (no IMU data yet).
  std::optional<AimCommand> onFrame(const cv::Mat& bgr, int64_t t_capture_ns,
                                    int64_t t_delivery_ns);

  // The match's enemy color, as the MCU's status message says; before the first status,
  // config().enemy_color.
  void setEnemyColor(Color color) { enemy_color_ = color; }
  Color enemyColor() const { return enemy_color_; }
  const FrameDiagnostics& diagnostics() const { return diagnostics_; }
  const TrackerConfig& config() const { return config_; }
  const AttitudeEkf& attitude() const { return attitude_; }
  // Fitted in the ground frame (own_motion.hpp); diagnostics().predicted is relative to us.
  const TargetEstimator& estimator() const { return *estimator_; }
  const OwnMotion& ownMotion() const { return own_motion_; }

 private:
  // The pitch of plates of this class (outpost or robot; the model's count without a class).
  double platePitch(int number) const;
  std::vector<SolvedArmor> solveTargets(const std::vector<ArmorDetection>& detections, double t,
                                        const Eigen::Quaterniond& q_nb) const;
  // Classifies the detections, dropping negative and unsure ones, and sizes them by class.
  void classify(const cv::Mat& bgr, FrameDiagnostics& diag);
  // The enemy plates of the most wanted class present (all of them without a classifier).
  std::vector<ArmorDetection> selectTarget(const std::vector<ArmorDetection>& detections,
                                           int& target_number) const;
  // Switches the spinning-robot model to the armor count the target's class implies, once
  // that class has led for model_switch_frames frames in a row.
  void selectModel(int target_number, const std::vector<ArmorDetection>& targets);

  const TrackerConfig config_;  // fixed at construction: run-time facts are state below
  Color enemy_color_;
  ArmorDetector detector_;
  PnpSolver pnp_;
  KnownPitchPoseSolver known_pitch_pnp_;
  CameraExtrinsics extrinsics_;
  AttitudeEkf attitude_;
  PoseHistory history_;
  OwnMotion own_motion_;
  std::unique_ptr<NumberClassifier> classifier_;  // null: classifier disabled
  PlateSizeMemory plate_sizes_;
  std::unique_ptr<TargetEstimator> estimator_;
  int armor_count_;              // the spinning-robot model's, as built
  int pending_armor_count_ = 0;  // the count the recent frames ask for
  int pending_frames_ = 0;
  TrackStateMachine state_machine_;
  AimController aim_;
  FrameDiagnostics diagnostics_;
};

// Gimbal (barrel = b-frame x) yaw and pitch in the n-frame for an attitude.
void barrelAngles(const Eigen::Quaterniond& q_nb, double& yaw, double& pitch);
// The same with their rates, for a body turning at omega_b (rad/s, b-frame).
BarrelState barrelState(const Eigen::Quaterniond& q_nb, const Eigen::Vector3d& omega_b);

// The command for an aim decision made at t (IMU clock) for the moment t + lead, with the
// gimbal attitude q_nb at t; without a valid decision it asks the firmware to hold. Fires
// only while tracking.
AimCommand makeAimCommand(const AimResult* aim, double t, double lead,
                          const Eigen::Quaterniond& q_nb, TrackState state);

std::unique_ptr<TargetEstimator> makeEstimator(const TrackerConfig& config);

// The ONNX classifier of config.classifier (null when disabled). Throws ConfigError naming the
// model file and key classifier.model when it is missing or not a usable net.
std::unique_ptr<NumberClassifier> makeNumberClassifier(const TrackerConfig& config);

// The spinning-robot armor count a target class implies (outpost 3, a large 3/4/5 plate:
// balance 2, other robots 4), or `fallback` for a class that says nothing (base, unknown).
int armorCountForClass(int number, ArmorType type, int fallback);

}  // namespace tracker
