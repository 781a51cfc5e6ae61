#include "tracker/pipeline/tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tracker/core/angles.hpp"
#include "tracker/core/strict_yaml.hpp"
#include "tracker/estimation/measurement_noise.hpp"
#include "tracker/estimation/moving_origin_target.hpp"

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

BarrelState barrelState(const Eigen::Quaterniond& q_nb, const Eigen::Vector3d& omega_b) {
  BarrelState b;
  barrelAngles(q_nb, b.yaw, b.pitch);
  const Eigen::Vector3d d = q_nb * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d d_dot = q_nb * omega_b.cross(Eigen::Vector3d::UnitX());
  const double h = std::hypot(d.x(), d.y());
  if (h < 1e-9) return b;  // pointing straight up or down: yaw is undefined
  b.yaw_rate = (d.x() * d_dot.y() - d.y() * d_dot.x()) / (h * h);
  const double h_dot = (d.x() * d_dot.x() + d.y() * d_dot.y()) / h;
  b.pitch_rate = (d_dot.z() * h - d.z() * h_dot) / d.squaredNorm();
  return b;
}

std::unique_ptr<TargetEstimator> makeEstimator(const TrackerConfig& config) {
  if (config.estimator == EstimatorKind::ArmorCv)
    return std::make_unique<ArmorCvFilter>(config.armor_cv);
  return std::make_unique<SpinningRobotFilter>(config.spinning_robot);
}

std::unique_ptr<NumberClassifier> makeNumberClassifier(const TrackerConfig& config) {
  if (!config.classifier.enabled) return nullptr;
  const std::string path = numberModelPath(config);
  try {
    return std::make_unique<OnnxNumberClassifier>(path, NumberPatchParams{},
                                                  config.classifier.min_score);
  } catch (const std::runtime_error& e) {
    throw ConfigError(
        path, "classifier.model",
        std::string(e.what()) + " (set classifier.model, or classifier.enabled: false)");
  }
}

int armorCountForClass(int number, ArmorType type, int fallback) {
  if (number == kOutpostClass) return 3;
  if (number >= 3 && number <= 5 && type == ArmorType::Large) return 2;
  if (number >= kSentryClass && number <= 5) return 4;
  return fallback;
}

Tracker::Tracker(const TrackerConfig& config)
    : config_(config),
      enemy_color_(config.enemy_color),
      detector_(config.detector),
      pnp_(config.camera, config.pnp_method),
      known_pitch_pnp_(config.camera, config.plate_pose.keypoint_noise_px),
      extrinsics_(config.extrinsics),
      attitude_(config.attitude),
      history_(config.pose_history),
      classifier_(makeNumberClassifier(config)),
      plate_sizes_(config.classifier.plate_size),
      estimator_(makeEstimator(config)),
      armor_count_(config.spinning_robot.armor_count),
      state_machine_(config.state_machine),
      aim_(config.aim, config.ballistics) {}

void Tracker::onImu(const ImuSample& sample) {
  if (attitude_.update(sample)) history_.push(sample.t_ns, attitude_.q_nb());
}

void Tracker::onChassisVelocity(const ChassisVelocitySample& sample) {
  std::optional<Eigen::Quaterniond> q_nb = history_.atImuTime(sample.t_ns);
  // Stamped after the newest IMU sample (odometry has its own clock ticks): that attitude is
  // at most one IMU period old.
  if (!q_nb && attitude_.initialized() && sample.t_ns >= attitude_.lastStampNs())
    q_nb = attitude_.q_nb();
  if (!q_nb) return;  // no attitude yet: the velocity has no n-frame direction
  own_motion_.add(sample.t_ns * kNsToS, *q_nb * sample.velocity_b);
}

double Tracker::platePitch(int number) const {
  const bool outpost = number == kOutpostClass || (number < 0 && armor_count_ == 3);
  return outpost ? config_.plate_pose.outpost_pitch_rad : config_.plate_pose.pitch_rad;
}

std::vector<SolvedArmor> Tracker::solveTargets(const std::vector<ArmorDetection>& detections,
                                               double t, const Eigen::Quaterniond& q_nb) const {
  const Eigen::Matrix3d R_n_c = q_nb.toRotationMatrix() * extrinsics_.C_cb();
  std::vector<SolvedArmor> out;
  for (const ArmorDetection& d : detections) {
    const std::optional<ArmorPose> pose = pnp_.solve(d);
    if (!pose) continue;
    SolvedArmor s{d, *pose, {}};
    ArmorMeasurement& m = s.measurement;
    m.t = t;
    m.type = d.type;
    m.number = d.number;
    if (config_.plate_pose.known_pitch) {
      const std::optional<KnownPitchPose> fit =
          known_pitch_pnp_.solve(d.keypoints, d.type, *pose, R_n_c, platePitch(d.number));
      if (!fit) continue;
      s.pose.position_c = fit->position_c;
      s.pose.R_c_armor = fit->R_c_armor;
      s.pose.reprojection_error_px = fit->reprojection_error_px;
      m.covariance = R_n_c * fit->covariance.topLeftCorner<3, 3>() * R_n_c.transpose();
      m.position_yaw_covariance = R_n_c * fit->covariance.topRightCorner<3, 1>();
      m.yaw_variance = fit->covariance(3, 3);
    } else {
      m.covariance = measurementCovarianceNav(pose->position_c, extrinsics_.C_cb(), q_nb,
                                              config_.measurement_noise);
    }
    m.position = extrinsics_.cameraToNav(q_nb, s.pose.position_c);
    m.covariance += tiltCovarianceNav(m.position, attitude_.covariance().topLeftCorner<3, 3>());
    // The armor frame's z points into the plate, so the outward normal is its -z.
    const Eigen::Vector3d normal_n = R_n_c * (s.pose.R_c_armor * -Eigen::Vector3d::UnitZ());
    m.yaw = std::atan2(normal_n.y(), normal_n.x());
    out.push_back(s);
  }
  return out;
}

void Tracker::classify(const cv::Mat& bgr, FrameDiagnostics& diag) {
  if (!classifier_) return;
  diag.detections =
      keepClassifiedPlates(*classifier_, bgr, diag.detections, diag.classifier_rejected);
  plate_sizes_.apply(diag.detections);
}

std::vector<ArmorDetection> Tracker::selectTarget(const std::vector<ArmorDetection>& detections,
                                                  int& target_number) const {
  target_number = -1;
  std::vector<ArmorDetection> out;
  if (!classifier_) {
    for (const ArmorDetection& d : detections)
      if (d.color == enemy_color_) out.push_back(d);
    return out;
  }
  const std::vector<int>& priority = config_.classifier.priority;
  auto rank = [&priority](int number) {
    const auto it = std::find(priority.begin(), priority.end(), number);
    return it == priority.end() ? -1 : static_cast<int>(it - priority.begin());
  };
  int best_rank = -1;
  for (const ArmorDetection& d : detections) {
    const int r = rank(d.number);
    if (d.color == enemy_color_ && r >= 0 && (best_rank < 0 || r < best_rank)) best_rank = r;
  }
  if (best_rank < 0) return out;
  target_number = priority[static_cast<std::size_t>(best_rank)];
  for (const ArmorDetection& d : detections)
    if (d.color == enemy_color_ && d.number == target_number) out.push_back(d);
  return out;
}

void Tracker::selectModel(int target_number, const std::vector<ArmorDetection>& targets) {
  if (!config_.classifier.select_model || config_.estimator != EstimatorKind::SpinningRobot ||
      targets.empty())
    return;
  const int large =
      static_cast<int>(std::count_if(targets.begin(), targets.end(), [](const ArmorDetection& d) {
        return d.type == ArmorType::Large;
      }));
  const ArmorType type =
      2 * large > static_cast<int>(targets.size()) ? ArmorType::Large : ArmorType::Small;
  const int wanted = armorCountForClass(target_number, type, config_.spinning_robot.armor_count);
  if (wanted == armor_count_) {
    pending_frames_ = 0;
    return;
  }
  pending_frames_ = wanted == pending_armor_count_ ? pending_frames_ + 1 : 1;
  pending_armor_count_ = wanted;
  if (pending_frames_ < config_.classifier.model_switch_frames) return;
  // A different robot (or a first look at it): start its own model from scratch.
  TrackerConfig changed = config_;
  changed.spinning_robot.armor_count = wanted;
  estimator_ = makeEstimator(changed);
  armor_count_ = wanted;
  pending_frames_ = 0;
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

std::optional<AimCommand> Tracker::onFrame(const cv::Mat& bgr, int64_t t_capture_ns,
                                           int64_t t_delivery_ns) {
  const auto start = SteadyClock::now();
  FrameDiagnostics& diag = diagnostics_;
  diag = FrameDiagnostics{};
  diag.t_capture_ns = t_capture_ns;
  diag.t_imu_ns = t_capture_ns - history_.cameraClockOffsetNs();
  const double t = diag.t_imu_ns * kNsToS;
  // A delivery stamped before the capture (a bad stamp) counts as no latency.
  const double t_now = std::max(t, t_delivery_ns * kNsToS);
  diag.delivery_latency_ms = (t_now - t) * 1e3;

  diag.detections = detector_.detect(bgr);
  classify(bgr, diag);  // part of the detect stage's time: its budget includes the classifier
  diag.timing_ms.detect = msSince(start);

  const std::optional<Eigen::Quaterniond> q_nb = history_.at(t_capture_ns);
  if (!q_nb) {
    diag.timing_ms.total = msSince(start);
    return std::nullopt;
  }
  diag.attitude_valid = true;
  diag.q_nb = *q_nb;

  auto stage = SteadyClock::now();
  const std::vector<ArmorDetection> wanted = selectTarget(diag.detections, diag.target_number);
  selectModel(diag.target_number, wanted);
  diag.estimator_armor_count = config_.estimator == EstimatorKind::SpinningRobot ? armor_count_ : 0;
  diag.targets = solveTargets(wanted, t, *q_nb);
  diag.timing_ms.pnp = msSince(stage);

  stage = SteadyClock::now();
  std::vector<ArmorMeasurement> measurements;
  for (const SolvedArmor& s : diag.targets) measurements.push_back(s.measurement);
  // The estimator fits in the ground frame, where the target's motion is its own; aim and
  // diagnostics see it from us, carried along at our velocity as the projectile will be.
  const Eigen::Vector3d own_position = own_motion_.displacementAt(t);
  toGroundFrame(measurements, own_position);
  const MovingOriginTarget from_us(*estimator_, t, own_position, own_motion_.velocityAt(t));
  diag.state = state_machine_.update(!measurements.empty(), t);
  if (diag.state == TrackState::Lost) {
    estimator_->reset();
  } else {
    estimator_->update(t, measurements);
  }
  diag.estimator_initialized = estimator_->initialized();
  diag.estimator_reset = estimator_->lastUpdateReset();
  if (estimator_->initialized()) diag.predicted = from_us.armorsAt(t);
  diag.timing_ms.filter = msSince(stage);

  stage = SteadyClock::now();
  // The fire decision starts from the barrel now (the attitude and rate at the newest IMU
  // sample: the feeder hands over every sample up to the delivery).
  const BarrelState barrel = attitude_.initialized()
                                 ? barrelState(attitude_.q_nb(), attitude_.angularVelocity())
                                 : barrelState(*q_nb, Eigen::Vector3d::Zero());
  if (estimator_->initialized() && diag.state != TrackState::Lost)
    diag.aim = aim_.compute(from_us, t_now, barrel);
  const double lead = (t_now - t) + config_.aim.compute_latency + config_.aim.command_latency;
  const AimCommand cmd =
      makeAimCommand(diag.aim ? &*diag.aim : nullptr, t, lead, *q_nb, diag.state);
  diag.timing_ms.aim = msSince(stage);
  diag.timing_ms.total = msSince(start);
  return cmd;
}

}  // namespace tracker
