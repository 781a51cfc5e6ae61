#include "sim/tracker_link.hpp"

#include "sim/exe_tracker_link.hpp"
#include "sim/oracle_target.hpp"
#include "sim/runner.hpp"
#include "sim/wire_round_trip.hpp"
#include "tracker/tracker_feeder.hpp"

namespace sim {

namespace {

class NoTracker : public TrackerLink {
 public:
  void onImu(const tracker::ImuSample&) override {}
  std::optional<tracker::AimCommand> onFrame(const cv::Mat&, int64_t, int64_t) override { return std::nullopt; }
  const tracker::FrameDiagnostics* diagnostics() const override { return nullptr; }
};

class InProcessTracker : public TrackerLink {
 public:
  explicit InProcessTracker(const tracker::TrackerConfig& config) : tracker_(config), feeder_(tracker_) {}
  void onImu(const tracker::ImuSample& sample) override { feeder_.pushImu(throughWire(sample)); }
  std::optional<tracker::AimCommand> onFrame(const cv::Mat& frame, int64_t t_capture_ns,
                                             int64_t t_delivery_ns) override {
    const std::optional<tracker::AimCommand> cmd = feeder_.pushFrame(frame, t_capture_ns, t_delivery_ns);
    if (!cmd) return std::nullopt;
    return throughWire(*cmd);
  }
  const tracker::FrameDiagnostics* diagnostics() const override { return &tracker_.diagnostics(); }

 private:
  tracker::Tracker tracker_;
  tracker::TrackerFeeder feeder_;
};

// Perfect knowledge: the true target and the true gimbal attitude at delivery time, fed to
// the production aim controller. Its n-frame is the world's axes at our gimbal pivot.
class OracleTracker : public TrackerLink {
 public:
  OracleTracker(const tracker::TrackerConfig& config, const World& world)
      : world_(world),
        target_(world),
        aim_(config.aim, config.ballistics),
        lead_(config.aim.processing_latency + config.aim.command_latency) {}
  void onImu(const tracker::ImuSample&) override {}
  bool needsImages() const override { return false; }
  const tracker::FrameDiagnostics* diagnostics() const override { return &diag_; }

  std::optional<tracker::AimCommand> onFrame(const cv::Mat&, int64_t, int64_t t_delivery_ns) override {
    const double t = t_delivery_ns * 1e-9;
    const Pose imu = world_.imuPose();
    target_.setFrame(Eigen::Matrix3d::Identity(), imu.position);
    diag_ = tracker::FrameDiagnostics{};
    diag_.t_imu_ns = diag_.t_capture_ns = t_delivery_ns;
    diag_.attitude_valid = true;
    diag_.q_nb = Eigen::Quaterniond(imu.R);
    diag_.state = tracker::TrackState::Tracking;
    diag_.estimator_initialized = true;
    diag_.predicted = target_.armorsAt(t);
    double yaw_est = 0, pitch_est = 0;
    tracker::barrelAngles(diag_.q_nb, yaw_est, pitch_est);
    diag_.aim = aim_.compute(target_, t, yaw_est, pitch_est);
    return tracker::makeAimCommand(&*diag_.aim, t, lead_, diag_.q_nb, diag_.state);
  }

 private:
  const World& world_;
  OracleTarget target_;
  tracker::AimController aim_;
  double lead_;
  tracker::FrameDiagnostics diag_;
};

}  // namespace

std::unique_ptr<TrackerLink> makeTrackerLink(const RunOptions& options, const tracker::TrackerConfig& config,
                                             const World& world, const std::string& work_dir) {
  switch (options.tracker) {
    case TrackerKind::None: return std::make_unique<NoTracker>();
    case TrackerKind::InProcess: return std::make_unique<InProcessTracker>(config);
    case TrackerKind::Oracle: return std::make_unique<OracleTracker>(config, world);
    case TrackerKind::Executable: {
      ExeLinkOptions exe;
      exe.executable = options.tracker_executable;
      exe.work_dir = work_dir;
      exe.config = options.tracker_config_yaml;
      exe.our_color = config.enemy_color == tracker::Color::Red ? tracker::Color::Blue : tracker::Color::Red;
      return makeExeTrackerLink(exe);
    }
  }
  return nullptr;
}

}  // namespace sim
