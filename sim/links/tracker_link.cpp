#include "sim/links/tracker_link.hpp"

#include "sim/links/exe_tracker_link.hpp"
#include "sim/links/oracle_target.hpp"
#include "sim/links/serial_tracker_link.hpp"
#include "tracker/app/frame_processor.hpp"
#include "tracker/estimation/moving_origin_target.hpp"

namespace sim {

namespace {

constexpr uint64_t kSerialStream = 0x73657269;  // "seri": clock-sync jitter

class NoTracker : public TrackerLink {
 public:
  void onImu(const tracker::ImuSample&, int64_t) override {}
  std::optional<tracker::AimCommand> onFrame(const cv::Mat&, int64_t, int64_t) override {
    return std::nullopt;
  }
  const tracker::FrameDiagnostics* diagnostics() const override { return nullptr; }
};

// armor_tracker's frame loop in this process: the same FrameProcessor, bytes and clock.
class InProcessTracker : public SerialTrackerLink {
 public:
  InProcessTracker(const Scenario& scenario, uint64_t seed, const tracker::TrackerConfig& config,
                   tracker::Color our_color)
      : SerialTrackerLink(scenario, seed),
        processor_(tracker::drivers::FrameProcessorParams{}, config) {
    start(our_color);
  }

 private:
  void toTracker(const std::vector<uint8_t>& bytes, int64_t host_ns) override {
    processor_.onBytes(bytes.data(), bytes.size(), host_ns);
  }

  FrameReply exchangeFrame(const cv::Mat& frame, int64_t stamp_host_ns,
                           int64_t host_now_ns) override {
    FrameReply reply;
    reply.serial = processor_.syncRequestIfDue(host_now_ns);
    tracker::drivers::CameraFrame camera_frame;
    camera_frame.bgr = frame;
    camera_frame.stamp_ns = stamp_host_ns;
    const tracker::drivers::FrameAnswer answer = processor_.process(camera_frame, host_now_ns);
    reply.serial.insert(reply.serial.end(), answer.serial.begin(), answer.serial.end());
    if (answer.processed) reply.diagnostics = processor_.diagnostics();
    return reply;
  }

  tracker::drivers::FrameProcessor processor_;
};

// Perfect knowledge: the true target and the true gimbal attitude at delivery time, fed to
// the production aim controller. Its n-frame is the world's axes at our gimbal pivot, and
// like the tracker it aims from an origin carried along at the velocity every shot inherits
// (the muzzle's, now): otherwise our own motion during latency and flight goes unaimed.
class OracleTracker : public TrackerLink {
 public:
  OracleTracker(const tracker::TrackerConfig& config, const World& world, bool causal)
      : causal_(causal),
        world_(world),
        target_(world),
        aim_(config.aim, config.ballistics),
        lead_(config.aim.compute_latency + config.aim.command_latency) {}
  void onImu(const tracker::ImuSample&, int64_t) override {}
  bool needsImages() const override { return false; }
  const tracker::FrameDiagnostics* diagnostics() const override { return &diag_; }

  std::optional<tracker::AimCommand> onFrame(const cv::Mat&, int64_t t_capture_ns,
                                             int64_t t_delivery_ns) override {
    const double t = t_delivery_ns * 1e-9;
    // What the frame shows is the present; the latency since is predicted like the rest.
    if (causal_) target_.predictFrom(t_capture_ns * 1e-9);
    const Pose imu = world_.imuPose();
    target_.setFrame(Eigen::Matrix3d::Identity(), imu.position);
    diag_ = tracker::FrameDiagnostics{};
    diag_.t_imu_ns = diag_.t_capture_ns = t_delivery_ns;
    diag_.attitude_valid = true;
    diag_.q_nb = Eigen::Quaterniond(imu.R);
    diag_.state = tracker::TrackState::Tracking;
    diag_.estimator_initialized = true;
    const tracker::MovingOriginTarget from_us(target_, t, Eigen::Vector3d::Zero(),
                                              world_.muzzleVelocity());
    diag_.predicted = from_us.armorsAt(t);
    diag_.aim =
        aim_.compute(from_us, t, tracker::barrelState(diag_.q_nb, world_.imuAngularVelocity()));
    return tracker::makeAimCommand(&*diag_.aim, t, lead_, diag_.q_nb, diag_.state);
  }

 private:
  bool causal_;
  const World& world_;
  OracleTarget target_;
  tracker::AimController aim_;
  double lead_;
  tracker::FrameDiagnostics diag_;
};

// The oracle is the physical limit: it knows the loop's true remaining latency (delivery to
// command landing); the real tracker uses its own configured estimate.
tracker::TrackerConfig oracleConfig(const Scenario& scenario, tracker::TrackerConfig config) {
  config.aim.compute_latency = scenario.link.compute_latency_ms * 1e-3;
  config.aim.command_latency = scenario.link.command_latency_ms * 1e-3;
  return config;
}

}  // namespace

const char* toString(TrackerKind k) {
  switch (k) {
    case TrackerKind::None:
      return "none";
    case TrackerKind::InProcess:
      return "inproc";
    case TrackerKind::Oracle:
      return "oracle";
    case TrackerKind::CausalOracle:
      return "oracle_causal";
    case TrackerKind::Executable:
      return "exe";
  }
  return "?";
}

namespace {
constexpr TrackerKind kBuiltInKinds[] = {TrackerKind::None, TrackerKind::InProcess,
                                         TrackerKind::Oracle, TrackerKind::CausalOracle};
}  // namespace

std::optional<TrackerKind> builtInTrackerKind(const std::string& name) {
  for (const TrackerKind k : kBuiltInKinds)
    if (name == toString(k)) return k;
  return std::nullopt;
}

std::string builtInTrackerNames() {
  std::string names;
  for (const TrackerKind k : kBuiltInKinds)
    names += std::string(names.empty() ? "" : ", ") + toString(k);
  return names;
}

std::unique_ptr<TrackerLink> makeTrackerLink(TrackerKind kind, const Scenario& scenario,
                                             const TrackerSetup& setup, const World& world,
                                             const std::string& executable,
                                             const std::string& work_dir) {
  const uint64_t seed = deriveSeed(scenario.seed, kSerialStream);
  // The match's one color fact: the MCU's status message tells the tracker our color.
  const tracker::Color our_color =
      scenario.enemy.color == tracker::Color::Red ? tracker::Color::Blue : tracker::Color::Red;
  switch (kind) {
    case TrackerKind::None:
      return std::make_unique<NoTracker>();
    case TrackerKind::InProcess:
      return std::make_unique<InProcessTracker>(scenario, seed, setup.config, our_color);
    case TrackerKind::Oracle:
    case TrackerKind::CausalOracle:
      return std::make_unique<OracleTracker>(oracleConfig(scenario, setup.config), world,
                                             kind == TrackerKind::CausalOracle);
    case TrackerKind::Executable: {
      ExeLinkOptions exe;
      exe.executable = executable;
      exe.work_dir = work_dir;
      exe.config = setup.yaml;
      exe.our_color = our_color;
      return makeExeTrackerLink(exe, scenario, seed);
    }
  }
  return nullptr;
}

}  // namespace sim
