#include "sim/run/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <optional>

#include <unistd.h>

#include "sim/links/oracle_target.hpp"
#include "sim/links/tracker_link.hpp"
#include "sim/plant/gimbal_firmware.hpp"
#include "sim/plant/gimbal_mechanics.hpp"
#include "sim/plant/gimbal_script_controller.hpp"
#include "sim/plant/projectile_field.hpp"
#include "sim/plant/shooter.hpp"
#include "sim/render/chase_view.hpp"
#include "sim/render/egl_context.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/render/side_by_side.hpp"
#include "sim/render/video_overlay.hpp"
#include "sim/render/video_writer.hpp"
#include "sim/run/camera_pipeline.hpp"
#include "sim/run/metrics.hpp"
#include "sim/run/run_timing.hpp"
#include "sim/sensors/imu_model.hpp"
#include "sim/world/calibration_error.hpp"
#include "sim/world/robot_mjcf.hpp"
#include "sim/world/world.hpp"

namespace sim {

namespace {

using SteadyClock = RunTiming::Clock;

// Independent seeded streams, one per noise source (DESIGN.md; the camera's: camera_pipeline.cpp).
constexpr uint64_t kImuStream = 0x696d75;          // "imu"
constexpr uint64_t kShooterStream = 0x73686f6f74;  // "shoot"
constexpr uint64_t kLinkStream = 0x6c696e6b;       // "link"
constexpr uint64_t kOdometryStream = 0x6f646f6d;   // "odom"
constexpr uint64_t kMechanicsStream = 0x6d656368;  // "mech"

int64_t toNs(double t) { return std::llround(t * 1e9); }

GimbalFirmwareParams firmwareParams(const GimbalSpec& g) {
  GimbalFirmwareParams p;
  p.yaw.torque_limit = g.yaw_torque_limit;
  p.pitch.torque_limit = g.pitch_torque_limit;
  p.pitch_min = g.pitch_min;
  p.pitch_max = g.pitch_max;
  return p;
}

struct TimedImu {
  double delivery;
  tracker::ImuSample sample;
};

struct TimedChassisVelocity {
  double delivery;
  tracker::ChassisVelocitySample sample;
};

struct TimedCommand {
  double apply;
  tracker::AimCommand command;
};

// `robots`: name the robot of each plate hit (only with a second enemy, so that one-enemy
// logs stay as they were).
nlohmann::json shotLog(const std::vector<ShotOutcome>& outcomes, bool robots) {
  nlohmann::json log = nlohmann::json::array();
  for (const ShotOutcome& o : outcomes) {
    nlohmann::json entry = {{"t_exit", o.t_exit}, {"t_end", o.t_end}, {"hit", o.hit}};
    if (o.hit || o.rejected) {
      entry["plate"] = o.plate;
      if (robots) entry["robot"] = o.robot;
      entry["incidence_deg"] = o.incidence_rad * 180.0 / M_PI;
      if (o.rejected) entry["rejected"] = toString(*o.rejected);
      entry["impact_mm"] = {o.impact_on_plate.x() * 1e3, o.impact_on_plate.y() * 1e3};
    } else {
      entry["closest_approach_mm"] = o.closest_approach * 1e3;
    }
    log.push_back(entry);
  }
  return log;
}

nlohmann::json calibrationJson(const CalibrationDraw& d) {
  return {{"focal_rel", d.focal_rel},
          {"principal_px", {d.principal_px.x(), d.principal_px.y()}},
          {"camera_barrel_mrad", {d.camera_barrel_mrad.x(), d.camera_barrel_mrad.y()}},
          {"imu_camera_offset_ms", d.imu_camera_offset_ms},
          {"muzzle_speed_bias", d.muzzle_speed_bias}};
}

// The firmware's own view of its axes: yaw in its inertial reference (chassis + joint, as a
// gimbal IMU would give it), pitch from the encoder.
void firmwareAxes(const World& world, AxisState& yaw, AxisState& pitch) {
  const PlanarState chassis = world.chassisState();
  yaw = {chassis.yaw + world.gimbalYaw(), chassis.yaw_rate + world.gimbalYawRate()};
  pitch = {world.gimbalPitch(), world.gimbalPitchRate()};
}

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  void update(double t, double duration, int shots, int hits) {
    if (!enabled_) return;
    const int percent = static_cast<int>(100.0 * t / duration);
    if (percent == last_percent_) return;
    last_percent_ = percent;
    std::fprintf(stderr, "\r%3d%%  t %.2f / %.2f s  shots %d  hits %d", percent, t, duration, shots,
                 hits);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  int last_percent_ = -1;
};

class Run {
 public:
  // The world, sensors and shooter run on the true plant (the scenario with its drawn
  // calibration errors); the tracker was configured from the nominal scenario.
  Run(const Scenario& scenario, const RunOptions& options)
      : calibration_(drawCalibrationError(scenario.calibration_error, scenario.seed)),
        plant_(truePlant(scenario, calibration_)),
        opt_(options),
        world_(plant_),
        link_(makeTrackerLink(options.tracker, plant_, options.tracker_setup, world_,
                              options.tracker_executable, options.out_dir)),
        imu_(plant_.imu, deriveSeed(plant_.seed, kImuStream)),
        shooter_(plant_.shooter, deriveSeed(plant_.seed, kShooterStream)),
        firmware_(firmwareParams(plant_.gimbal)),
        mechanics_(plant_.mechanics, deriveSeed(plant_.seed, kMechanicsStream)),
        script_(plant_.gimbal),
        projectiles_(world_, plant_.shooter.drag_k, plant_.armor_sensor),
        oracle_(world_),
        metrics_(trueBallistics(), plant_.enemy.color),
        overlay_(options.tracker_setup.config.camera, options.tracker_setup.config.extrinsics),
        link_rng_(deriveSeed(plant_.seed, kLinkStream)),
        odometry_rng_(deriveSeed(plant_.seed, kOdometryStream)),
        progress_(options.progress) {
    if (link_->needsImages() || opt_.video || opt_.video_on_fail) {
      egl_.emplace(opt_.egl_device);
      renderer_.emplace(world_, *egl_);
      timing_.setGlRenderer(egl_->glRenderer());
    }
    camera_.emplace(plant_, renderer_ ? &*renderer_ : nullptr, timing_);
    camera_->showProjectiles(&projectiles_);
    if (opt_.video || opt_.video_on_fail) {
      const std::string path = (std::filesystem::path(opt_.out_dir) / "video.mp4").string();
      // Gimbal camera (with overlays) on the left, the chase camera on the right.
      const cv::Size camera_size(plant_.camera.width, plant_.camera.height);
      chase_.emplace(world_, ChaseView::fitting(camera_size));
      video_.emplace(path, plant_.camera.fps, sideBySideSize(camera_size, chase_->size()));
    }
    const double odometry_rate = plant_.chassis.odometry.rate;
    odometry_every_ =
        odometry_rate > 0
            ? std::max(1, static_cast<int>(std::lround(plant_.physics_rate / odometry_rate)))
            : 0;
    gyro_sensor_ = sensorAddress(mjcf::kImuGyroSensor);
    accel_sensor_ = sensorAddress(mjcf::kImuAccelSensor);
    imu_every_ = std::max(1, static_cast<int>(std::lround(plant_.physics_rate / plant_.imu.rate)));
    firmware_.hold(plant_.gimbal.yaw, plant_.gimbal.pitch);
    if (mechanics_.elasticDrive()) {
      const Eigen::Vector2d load = world_.gimbalInertia();
      mechanics_.attachDrives(load.x(), load.y(), world_.gimbalYaw(), world_.gimbalPitch());
    }
    if (world_.robotCount() > 1) {
      second_oracle_.emplace(world_, 1);
      metrics_.setSecondEnemy(armorCount(plant_.enemy.type));
    }
  }

  RunResult execute() {
    const auto wall_start = SteadyClock::now();
    const int64_t steps = std::llround(plant_.duration * plant_.physics_rate);
    for (int64_t step = 0; step < steps; ++step) {
      const double t = world_.time();
      if (step % imu_every_ == 0) sampleImu(t);
      deliverImu(t);
      if (odometry_every_ > 0 && step % odometry_every_ == 0) sampleOdometry(t);
      deliverOdometry(t);
      camera_->capture(world_, t);
      while (std::optional<CapturedFrame> f = camera_->nextDelivered(t)) processFrame(t, *f);
      applyCommands(t);
      driveGimbal(t);
      fire(t);
      if (projectiles_.inFlight() > 0)
        projectiles_.step(t, world_.timestep(), world_.armorPlates());
      world_.step();
      world_.throwOnWarnings();
      if (opt_.progress)
        progress_.update(world_.time(), plant_.duration,
                         static_cast<int>(projectiles_.outcomes().size()), hits());
    }
    progress_.finish();
    const double wall = std::chrono::duration<double>(SteadyClock::now() - wall_start).count();

    RunResult result;
    metrics_.setShotsRefusedForHeat(shooter_.refusedForHeat());
    result.metrics =
        metrics_.toJson(static_cast<double>(steps) / plant_.physics_rate, projectiles_.outcomes());
    result.timing = timing_.toJson(wall, world_.time());
    result.shots = shotLog(projectiles_.outcomes(), world_.robotCount() > 1);
    result.calibration_error = calibrationJson(calibration_);
    result.expectations = checkExpectations(plant_.expect, result.metrics);
    result.passed = std::all_of(result.expectations.begin(), result.expectations.end(),
                                [](const ExpectationResult& e) { return e.passed; });
    if (video_ && opt_.video_on_fail && !opt_.video && result.passed) discardVideo();
    return result;
  }

 private:
  tracker::BallisticsParams trueBallistics() const {
    tracker::BallisticsParams b = opt_.tracker_setup.config.ballistics;
    b.muzzle_speed = plant_.shooter.speed;
    b.drag_coefficient = plant_.shooter.drag_k;
    return b;
  }

  int sensorAddress(const char* name) const {
    const int id = mj_name2id(world_.model(), mjOBJ_SENSOR, name);
    if (id < 0) throw std::runtime_error(std::string("model has no sensor ") + name);
    return world_.model()->sensor_adr[id];
  }

  int hits() const {
    return static_cast<int>(std::count_if(projectiles_.outcomes().begin(),
                                          projectiles_.outcomes().end(),
                                          [](const ShotOutcome& o) { return o.hit; }));
  }

  void sampleImu(double t) {
    const mjtNum* s = world_.data()->sensordata;
    const Eigen::Vector3d gyro(s[gyro_sensor_], s[gyro_sensor_ + 1], s[gyro_sensor_ + 2]);
    const Eigen::Vector3d accel(s[accel_sensor_], s[accel_sensor_ + 1], s[accel_sensor_ + 2]);
    tracker::ImuSample sample;
    sample.t_ns = toNs(t);
    imu_.sample(gyro, accel, sample.gyro, sample.accel);
    imu_queue_.push_back({t + plant_.imu.latency_ms * 1e-3, sample});
  }

  void deliverImu(double t) {
    while (!imu_queue_.empty() && imu_queue_.front().delivery <= t + 1e-9) {
      link_->onImu(imu_queue_.front().sample, toNs(t));
      imu_queue_.pop_front();
    }
  }

  // The MCU's wheel odometry: the pivot's true ground velocity in b-frame axes, plus noise.
  void sampleOdometry(double t) {
    const OdometrySpec& spec = plant_.chassis.odometry;
    std::normal_distribution<double> noise(0.0, spec.velocity_noise);
    tracker::ChassisVelocitySample sample;
    sample.t_ns = toNs(t);
    sample.velocity_b = world_.imuPose().R.transpose() * world_.pivotVelocity();
    if (spec.velocity_noise > 0)
      for (int i = 0; i < 3; ++i) sample.velocity_b[i] += noise(odometry_rng_);
    odometry_queue_.push_back({t + spec.latency_ms * 1e-3, sample});
  }

  void deliverOdometry(double t) {
    while (!odometry_queue_.empty() && odometry_queue_.front().delivery <= t + 1e-9) {
      link_->onChassisVelocity(odometry_queue_.front().sample, toNs(t));
      odometry_queue_.pop_front();
    }
  }

  void processFrame(double t, CapturedFrame& f) {
    const auto start = SteadyClock::now();
    const std::optional<tracker::AimCommand> cmd =
        link_->onFrame(f.image, f.timing.camera_stamp_ns, toNs(t));
    const tracker::FrameDiagnostics* diag = link_->diagnostics();
    if (link_->needsImages() && diag) {
      timing_.since(RunStage::Tracker, start);
      timing_.add(RunStage::Detect, diag->timing_ms.detect);
      timing_.add(RunStage::Pnp, diag->timing_ms.pnp);
      timing_.add(RunStage::Filter, diag->timing_ms.filter);
      timing_.add(RunStage::Aim, diag->timing_ms.aim);
    }
    metrics_.addFrame(f.truth, diag, f.own, link_->needsImages());
    if (diag && link_->needsImages())
      metrics_.addClockError(diag->t_capture_ns - f.timing.camera_stamp_ns);
    if (cmd) {
      std::normal_distribution<double> jitter(0.0, plant_.link.compute_jitter_ms * 1e-3);
      const double compute =
          std::max(0.0, plant_.link.compute_latency_ms * 1e-3 +
                            (plant_.link.compute_jitter_ms > 0 ? jitter(link_rng_) : 0.0));
      commands_.push_back({t + compute + plant_.link.command_latency_ms * 1e-3, *cmd});
      if (diag) addAimSample(t, *diag);
    }
    if (video_ && t >= opt_.video_from && t <= opt_.video_to) {
      const auto start_video = SteadyClock::now();
      HudInfo hud{t, static_cast<int>(projectiles_.outcomes().size()), hits(),
                  toString(opt_.tracker)};
      overlay_.draw(f.image, f.truth, diag, hud);
      const auto start_chase = SteadyClock::now();
      chase_->render(world_, projectiles_, *renderer_, chase_image_);
      timing_.since(RunStage::ChaseRender, start_chase);
      composeSideBySide(f.image, "gimbal camera", chase_image_, "chase camera", video_frame_);
      video_->write(video_frame_);
      timing_.since(RunStage::Video, start_video);
    }
  }

  void discardVideo() {
    const std::string path = video_->path();
    video_.reset();
    std::filesystem::remove(path);
  }

  // Aim error now: the barrel against the ideal ballistic direction to the aimed plate.
  void addAimSample(double t, const tracker::FrameDiagnostics& diag) {
    if (diag.state != tracker::TrackState::Tracking || !diag.aim || !diag.aim->valid) return;
    const OwnTruth own = ownTruth(world_);
    // The tracker's n-frame to world: C_world_n = C_world_b_true * C_b_n_est.
    const Eigen::Matrix3d C_world_n = own.R_world_b * diag.q_nb.conjugate().toRotationMatrix();
    const Eigen::Vector3d aim_world = C_world_n * diag.aim->aim_point + own.pivot_world;
    const Eigen::Vector3d barrel = own.R_world_b * Eigen::Vector3d::UnitX();
    // Both robots' plates: the tracker is not wrong to engage the second enemy.
    metrics_.addAimSample(t, aim_world, barrel, own, [this](double when) {
      std::vector<Eigen::Vector3d> centers, normals, second;
      oracle_.platesAt(when, centers, normals);
      if (second_oracle_) {
        second_oracle_->platesAt(when, second, normals);
        centers.insert(centers.end(), second.begin(), second.end());
      }
      return centers;
    });
  }

  void applyCommands(double t) {
    while (!commands_.empty() && commands_.front().apply <= t + 1e-9) {
      firmware_.receive(commands_.front().command);
      commands_.pop_front();
    }
  }

  void driveGimbal(double t) {
    if (opt_.tracker == TrackerKind::None) {
      const GimbalTorques tau = script_.torque(t, world_.gimbalYaw(), world_.gimbalYawRate(),
                                               world_.gimbalPitch(), world_.gimbalPitchRate());
      world_.setGimbalTorque(tau.yaw, tau.pitch);
      return;
    }
    AxisState yaw, pitch;
    firmwareAxes(world_, yaw, pitch);
    const GimbalTorques tau = mechanics_.motorTorques(firmware_.tick(t, yaw, pitch),
                                                      world_.gimbalYaw(), world_.gimbalPitch());
    const double dt = 1.0 / plant_.physics_rate;
    const GimbalTorques outside = mechanics_.disturbance(t, dt);
    if (!mechanics_.elasticDrive()) {
      world_.setGimbalTorque(tau.yaw, tau.pitch);
      world_.setGimbalDisturbance(outside.yaw, outside.pitch);
      return;
    }
    // The motors turn their rotors; only the drives' torques reach the joints.
    const GimbalSpec& g = plant_.gimbal;
    const GimbalTorques motor{std::clamp(tau.yaw, -g.yaw_torque_limit, g.yaw_torque_limit),
                              std::clamp(tau.pitch, -g.pitch_torque_limit, g.pitch_torque_limit)};
    const GimbalTorques drive =
        mechanics_.driveTorques(motor, world_.gimbalYaw(), world_.gimbalYawRate(),
                                world_.gimbalPitch(), world_.gimbalPitchRate(), dt);
    world_.setGimbalTorque(0.0, 0.0);
    world_.setGimbalDisturbance(drive.yaw + outside.yaw, drive.pitch + outside.pitch);
  }

  void fire(double t) {
    shooter_.tick(t, firmware_.firing());
    for (const Shot& shot : shooter_.takeExited(t)) {
      const Pose muzzle = world_.muzzlePose();
      const Eigen::Vector3d dir = shotDirection(muzzle.R, shot);
      // The projectile keeps the muzzle's own world velocity; the barrel speed adds to it.
      projectiles_.launch(t, muzzle.position, dir * shot.speed + world_.muzzleVelocity());
      mechanics_.shotFired(t);
    }
  }

  CalibrationDraw calibration_;
  Scenario plant_;
  const RunOptions& opt_;
  World world_;
  std::unique_ptr<TrackerLink> link_;
  ImuModel imu_;
  Shooter shooter_;
  GimbalFirmware firmware_;
  GimbalMechanics mechanics_;
  GimbalScriptController script_;
  ProjectileField projectiles_;
  OracleTarget oracle_;                        // the first enemy's plates (and the oracle's target)
  std::optional<OracleTarget> second_oracle_;  // the second enemy's plates, when there is one
  RunMetrics metrics_;
  VideoOverlay overlay_;
  std::mt19937_64 link_rng_;
  std::mt19937_64 odometry_rng_;
  ProgressLine progress_;
  RunTiming timing_;
  std::optional<EglContext> egl_;
  std::optional<OffscreenRenderer> renderer_;  // the gimbal camera's, also the chase view's
  std::optional<CameraPipeline> camera_;
  std::optional<VideoWriter> video_;
  std::optional<ChaseView> chase_;
  cv::Mat chase_image_, video_frame_;
  int gyro_sensor_ = 0, accel_sensor_ = 0, imu_every_ = 1;
  int odometry_every_ = 0;  // physics steps per odometry sample (0: none sent)

  std::deque<TimedImu> imu_queue_;
  std::deque<TimedChassisVelocity> odometry_queue_;
  std::deque<TimedCommand> commands_;
};

}  // namespace

RunResult runScenario(const Scenario& scenario, const RunOptions& options) {
  Run run(scenario, options);
  return run.execute();
}

nlohmann::json resultJson(const Scenario& scenario, const RunOptions& options,
                          const RunResult& result) {
  return {{"scenario", scenario.name},
          {"file", scenario.file},
          {"seed", scenario.seed},
          {"tracker", toString(options.tracker)},
          {"estimator", tracker::toString(options.tracker_setup.config.estimator)},
          {"passed", result.passed},
          {"metrics", result.metrics},
          {"calibration_error", result.calibration_error},
          {"expectations", toJson(result.expectations)},
          {"shots", result.shots},
          {"timing", result.timing}};
}

}  // namespace sim
