#include "tracker/pipeline/tracker.hpp"

#include <chrono>
#include <cmath>

#include "tracker/core/angles.hpp"
#include "tracker/estimation/measurement_noise.hpp"

namespace tracker {

namespace {

using SteadyClock = std::chrono::steady_clock;

double msSince(SteadyClock::time_point start) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - start).count();
}

constexpr double kNsToS = 1e-9;

}  // namespace

void barrelAngles(const Eigen::Quaterniond& q_nb, double& yaw, double& pitch) {
  const Eigen::Vector3d barrel = q_nb * Eigen::Vector3d::UnitX();
  yaw = std::atan2(barrel.y(), barrel.x());
  pitch = std::atan2(barrel.z(), std::hypot(barrel.x(), barrel.y()));
}

std::unique_ptr<TargetEstimator> makeEstimator(const TrackerConfig& config) {
  if (config.estimator == EstimatorKind::ArmorCv)
    return std::make_unique<ArmorCvFilter>(config.armor_cv);
  return std::make_unique<SpinningRobotFilter>(config.spinning_robot);
}

Tracker::Tracker(const TrackerConfig& config)
    : config_(config),
      enemy_color_(config.enemy_color),
      detector_(config.detector),
      pnp_(config.camera, config.pnp_method),
      extrinsics_(config.extrinsics),
      attitude_(config.attitude),
      history_(config.pose_history),
      estimator_(makeEstimator(config)),
      state_machine_(config.state_machine),
      aim_(config.aim, config.ballistics) {}

void Tracker::onImu(const ImuSample& sample) {
  if (attitude_.update(sample)) history_.push(sample.t_ns, attitude_.q_nb());
}

std::vector<SolvedArmor> Tracker::solveTargets(const std::vector<ArmorDetection>& detections,
                                               double t, const Eigen::Quaterniond& q_nb) const {
  std::vector<SolvedArmor> out;
  for (const ArmorDetection& d : detections) {
    if (d.color != enemy_color_) continue;
    const std::optional<ArmorPose> pose = pnp_.solve(d);
    if (!pose) continue;
    SolvedArmor s{d, *pose, {}};
    ArmorMeasurement& m = s.measurement;
    m.t = t;
    m.type = d.type;
    m.number = d.number;
    m.position = extrinsics_.cameraToNav(q_nb, pose->position_c);
    m.covariance = measurementCovarianceNav(pose->position_c, extrinsics_.C_cb(), q_nb,
                                            config_.measurement_noise);
    // The armor frame's z points into the plate, so the outward normal is its -z.
    const Eigen::Vector3d normal_n =
        q_nb * (extrinsics_.C_cb() * (pose->R_c_armor * -Eigen::Vector3d::UnitZ()));
    m.yaw = std::atan2(normal_n.y(), normal_n.x());
    out.push_back(s);
  }
  return out;
}

AimCommand makeAimCommand(const AimResult* aim, double t, double lead,
                          const Eigen::Quaterniond& q_nb, TrackState state) {
  AimCommand cmd;
  cmd.t_ref_ns = std::llround(t / kNsToS);
  barrelAngles(q_nb, cmd.yaw_est, cmd.pitch_est);
  cmd.state = state;
  if (!aim || !aim->valid) {
    // Nothing to aim at: ask the firmware to hold where the gimbal was at t.
    cmd.yaw_target = cmd.yaw_est;
    cmd.pitch_target = cmd.pitch_est;
    return cmd;
  }
  // The decision is for the moment the command lands (t + lead); referencing it to t with
  // the feed-forward rate lets the firmware extrapolate consistently (DESIGN.md).
  cmd.yaw_target = cmd.yaw_est + wrapToPi(aim->yaw - cmd.yaw_est) - aim->yaw_rate_ff * lead;
  cmd.pitch_target = aim->pitch - aim->pitch_rate_ff * lead;
  cmd.yaw_rate_ff = aim->yaw_rate_ff;
  cmd.pitch_rate_ff = aim->pitch_rate_ff;
  cmd.fire = aim->fire && state == TrackState::Tracking;
  return cmd;
}

std::optional<AimCommand> Tracker::onFrame(const cv::Mat& bgr, int64_t t_capture_ns) {
  const auto start = SteadyClock::now();
  FrameDiagnostics& diag = diagnostics_;
  diag = FrameDiagnostics{};
  diag.t_capture_ns = t_capture_ns;
  diag.t_imu_ns = t_capture_ns - history_.cameraClockOffsetNs();
  const double t = diag.t_imu_ns * kNsToS;

  diag.detections = detector_.detect(bgr);
  diag.timing_ms.detect = msSince(start);

  const std::optional<Eigen::Quaterniond> q_nb = history_.at(t_capture_ns);
  if (!q_nb) {
    diag.timing_ms.total = msSince(start);
    return std::nullopt;
  }
  diag.attitude_valid = true;
  diag.q_nb = *q_nb;

  auto stage = SteadyClock::now();
  diag.targets = solveTargets(diag.detections, t, *q_nb);
  diag.timing_ms.pnp = msSince(stage);

  stage = SteadyClock::now();
  std::vector<ArmorMeasurement> measurements;
  for (const SolvedArmor& s : diag.targets) measurements.push_back(s.measurement);
  diag.state = state_machine_.update(!measurements.empty(), t);
  if (diag.state == TrackState::Lost) {
    estimator_->reset();
  } else {
    estimator_->update(t, measurements);
  }
  diag.estimator_initialized = estimator_->initialized();
  diag.estimator_reset = estimator_->lastUpdateReset();
  if (estimator_->initialized()) diag.predicted = estimator_->armorsAt(t);
  diag.timing_ms.filter = msSince(stage);

  stage = SteadyClock::now();
  double yaw_est = 0, pitch_est = 0;
  barrelAngles(*q_nb, yaw_est, pitch_est);
  if (estimator_->initialized() && diag.state != TrackState::Lost)
    diag.aim = aim_.compute(*estimator_, t, yaw_est, pitch_est);
  const double lead = config_.aim.processing_latency + config_.aim.command_latency;
  const AimCommand cmd =
      makeAimCommand(diag.aim ? &*diag.aim : nullptr, t, lead, *q_nb, diag.state);
  diag.timing_ms.aim = msSince(stage);
  diag.timing_ms.total = msSince(start);
  return cmd;
}

}  // namespace tracker
