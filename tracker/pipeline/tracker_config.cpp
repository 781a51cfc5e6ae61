#include "tracker/pipeline/tracker_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "tracker/core/angles.hpp"
#include "tracker/core/strict_yaml.hpp"
#include "tracker/perception/number_classifier.hpp"

namespace tracker {

namespace {

const Range kPositive = Range::openMin(0.0, 1e9);
const Range kNonNegative = Range::closed(0.0, 1e9);
const Range kProbabilityChi2 = Range::openMin(0.0, 1e4);

void readCamera(StrictReader& r, CameraCalibration& c) {
  r.read("width", c.width, 16, 8192);
  r.read("height", c.height, 16, 8192);
  r.read("fx", c.K(0, 0), Range::openMin(0.0, 1e5), "px");
  r.read("fy", c.K(1, 1), Range::openMin(0.0, 1e5), "px");
  r.read("cx", c.K(0, 2), Range::closed(0.0, 8192.0), "px");
  r.read("cy", c.K(1, 2), Range::closed(0.0, 8192.0), "px");
  r.read("distortion", c.dist, Range::closed(-10.0, 10.0));
}

void readExtrinsics(StrictReader& r, CameraExtrinsicsParams& e) {
  Eigen::Vector3d zxy_deg(e.mount_z_rad, e.mount_x_rad, e.mount_y_rad);
  zxy_deg /= kDegToRad;
  if (r.read("mount_zxy_deg", zxy_deg, Range::closed(-30.0, 30.0), "deg")) {
    e.mount_z_rad = zxy_deg.x() * kDegToRad;
    e.mount_x_rad = zxy_deg.y() * kDegToRad;
    e.mount_y_rad = zxy_deg.z() * kDegToRad;
  }
  r.read("translation", e.t_cb_m, Range::closed(-2.0, 2.0), "m");
}

void readDetector(StrictReader& r, DetectorParams& d) {
  LightBarParams& b = d.light_bar;
  r.read("brightness_threshold", b.brightness_threshold, 1, 254);
  r.read("lit_margin_dn", b.lit_margin_dn, 0, 254);
  r.read("core_level", b.core_level, Range::openMax(0.0, 1.0));
  r.read("core_tip_level", b.core_tip_level, Range::openMax(0.0, 1.0));
  r.read("min_area_px", b.min_area_px, kNonNegative, "px");
  r.read("min_length_px", b.min_length_px, kNonNegative, "px");
  r.read("min_aspect_ratio", b.min_aspect_ratio, Range::closed(1.0, 100.0));
  r.read("max_aspect_ratio", b.max_aspect_ratio, Range::closed(1.0, 1000.0));
  r.read("max_tilt_deg", b.max_tilt_deg, Range::closed(0.0, 90.0), "deg");
  r.read("min_color_contrast", b.min_color_contrast, Range::closed(0.0, 1.0));
  r.read("glow_margin_dn", b.glow_margin_dn, 0, 254);
  r.read("color_pixel_fraction", b.color_pixel_fraction, Range::closed(0.0, 1.0));
  r.read("saturated_core_ratio", b.saturated_core_ratio, Range::closed(0.0, 1.0));
  r.read("refine_subpixel", b.refine_subpixel);
  ArmorPairParams& p = d.pair;
  r.read("min_length_ratio", p.min_length_ratio, Range::closed(0.0, 1.0));
  r.read("min_peak_ratio", p.min_peak_ratio, Range::closed(0.0, 1.0));
  r.read("max_angle_diff_deg", p.max_angle_diff_deg, Range::closed(0.0, 90.0), "deg");
  r.read("max_center_line_deviation_deg", p.max_center_line_deviation_deg, Range::closed(0.0, 90.0),
         "deg");
  r.read("min_small_center_ratio", p.min_small_center_ratio, Range::closed(0.0, 20.0));
  r.read("max_small_center_ratio", p.max_small_center_ratio, Range::closed(0.0, 20.0));
  r.read("max_large_center_ratio", p.max_large_center_ratio, Range::closed(0.0, 20.0));
  if (p.max_small_center_ratio <= p.min_small_center_ratio)
    r.fail("max_small_center_ratio", "expected a value above min_small_center_ratio");
  if (p.max_large_center_ratio <= p.max_small_center_ratio)
    r.fail("max_large_center_ratio", "expected a value above max_small_center_ratio");
}

void readAttitude(StrictReader& r, AttitudeEkfParams& a) {
  r.read("gyro_noise_density", a.gyro_noise_density, kPositive, "rad/s/sqrt(Hz)");
  r.read("gyro_bias_random_walk", a.gyro_bias_random_walk, kNonNegative, "rad/s^2/sqrt(Hz)");
  r.read("gyro_turn_on_bias_std", a.gyro_turn_on_bias_std, kNonNegative, "rad/s");
  r.read("accel_noise_density", a.accel_noise_density, kPositive, "m/s^2/sqrt(Hz)");
  r.read("accel_extra_std", a.accel_extra_std, kNonNegative, "m/s^2");
  r.read("gravity", a.gravity, Range::closed(9.0, 10.5), "m/s^2");
  r.read("initial_tilt_std", a.initial_tilt_std, kPositive, "rad");
  r.read("max_yaw_std", a.max_yaw_std, kPositive, "rad");
  r.read("accel_gate_chi2", a.accel_gate_chi2, kProbabilityChi2);
  r.read("max_dt_s", a.max_dt_s, Range::openMin(0.0, 10.0), "s");
}

void readPoseHistory(StrictReader& r, PoseHistoryParams& p) {
  r.read("capacity_s", p.capacity_s, Range::openMin(0.0, 60.0), "s");
  double offset_ms = p.camera_clock_offset_ns * 1e-6;
  if (r.read("camera_clock_offset_ms", offset_ms, Range::closed(-1000.0, 1000.0), "ms"))
    p.camera_clock_offset_ns = std::llround(offset_ms * 1e6);
  double extrapolation_ms = p.max_extrapolation_ns * 1e-6;
  if (r.read("max_extrapolation_ms", extrapolation_ms, Range::closed(0.0, 100.0), "ms"))
    p.max_extrapolation_ns = std::llround(extrapolation_ms * 1e6);
}

void readArmorCv(StrictReader& r, ArmorCvFilterParams& p) {
  r.read("accel_noise_x", p.accel_noise_x, kPositive, "m/s^2");
  r.read("accel_noise_y", p.accel_noise_y, kPositive, "m/s^2");
  r.read("accel_noise_z", p.accel_noise_z, kPositive, "m/s^2");
  r.read("initial_position_std", p.initial_position_std, kPositive, "m");
  r.read("initial_velocity_std", p.initial_velocity_std, kPositive, "m/s");
  r.read("switch_chi2", p.switch_chi2, kProbabilityChi2);
}

void readSpinningRobot(StrictReader& r, SpinningRobotFilterParams& p) {
  r.read("armor_count", p.armor_count, 2, 4);
  r.read("initial_radius", p.initial_radius, Range::closed(0.05, 1.0), "m");
  r.read("min_radius", p.min_radius, Range::closed(0.05, 1.0), "m");
  r.read("max_radius", p.max_radius, Range::closed(0.05, 1.0), "m");
  r.read("max_dz", p.max_dz, Range::closed(0.0, 1.0), "m");
  r.read("max_yaw_rate", p.max_yaw_rate, kPositive, "rad/s");
  r.read("accel_noise_xy", p.accel_noise_xy, kPositive, "m/s^2");
  r.read("accel_noise_z", p.accel_noise_z, kPositive, "m/s^2");
  r.read("yaw_accel_noise", p.yaw_accel_noise, kPositive, "rad/s^2");
  r.read("yaw_accel_noise_max", p.yaw_accel_noise_max, kPositive, "rad/s^2");
  r.read("nis_smoothing", p.nis_smoothing, Range::openMin(0.0, 1.0));
  r.read("yaw_jerk_noise", p.yaw_jerk_noise, kNonNegative, "rad/s^3");
  r.read("yaw_accel_time_constant", p.yaw_accel_time_constant, kPositive, "s");
  r.read("max_yaw_accel", p.max_yaw_accel, kPositive, "rad/s^2");
  r.read("initial_yaw_accel_std", p.initial_yaw_accel_std, kNonNegative, "rad/s^2");
  r.read("accel_jerk_noise_xy", p.accel_jerk_noise_xy, kNonNegative, "m/s^3");
  r.read("accel_time_constant", p.accel_time_constant, kPositive, "s");
  r.read("initial_accel_std_xy", p.initial_accel_std_xy, kNonNegative, "m/s^2");
  r.read("max_accel_xy", p.max_accel_xy, kPositive, "m/s^2");
  r.read("lead_min_speed", p.lead_min_speed, kNonNegative, "m/s");
  r.read("radius_noise", p.radius_noise, kNonNegative, "m/sqrt(s)");
  r.read("dz_noise", p.dz_noise, kNonNegative, "m/sqrt(s)");
  r.read("yaw_measurement_std", p.yaw_measurement_std, kPositive, "rad");
  r.read("initial_velocity_std", p.initial_velocity_std, kPositive, "m/s");
  r.read("initial_yaw_rate_std", p.initial_yaw_rate_std, kPositive, "rad/s");
  r.read("initial_radius_std", p.initial_radius_std, kPositive, "m");
  r.read("initial_dz_std", p.initial_dz_std, kPositive, "m");
  r.read("gate_chi2", p.gate_chi2, kProbabilityChi2);
  r.read("reopen_velocity_std", p.reopen_velocity_std, kNonNegative, "m/s");
  r.read("max_inconsistent_frames", p.max_inconsistent_frames, 1, 1000);
  r.read("max_gap", p.max_gap, kPositive, "s");
  if (p.min_radius >= p.max_radius) r.fail("max_radius", "expected a value above min_radius");
}

void readBallistics(StrictReader& r, BallisticsParams& b) {
  r.read("muzzle_speed", b.muzzle_speed, Range::openMin(0.0, 100.0), "m/s");
  r.read("drag_coefficient", b.drag_coefficient, Range::closed(0.0, 1.0), "1/m");
  r.read("gravity", b.gravity, Range::closed(0.0, 20.0), "m/s^2");
  r.read("muzzle_offset", b.muzzle_offset_b, Range::closed(-1.0, 1.0), "m");
  r.read("integration_step", b.integration_step, Range::openMin(0.0, 0.1), "s");
  r.read("max_range", b.max_range, kPositive, "m");
  r.read("max_flight_time", b.max_flight_time, Range::openMin(0.0, 10.0), "s");
  r.read("min_pitch", b.min_pitch, Range::closed(-1.57, 1.57), "rad");
  r.read("max_pitch", b.max_pitch, Range::closed(-1.57, 1.57), "rad");
  if (b.min_pitch >= b.max_pitch) r.fail("max_pitch", "expected a value above min_pitch");
}

// A delay configured in milliseconds, [0, 1000], kept in seconds.
void readDelayMs(StrictReader& r, const char* key, double& seconds) {
  double ms = seconds * 1e3;
  if (r.read(key, ms, Range::closed(0.0, 1000.0), "ms")) seconds = ms * 1e-3;
}

void readAim(StrictReader& r, AimParams& a) {
  if (r.take("processing_latency_ms"))
    r.fail("processing_latency_ms",
           "replaced by compute_latency_ms (frame delivery to command sent): the camera's "
           "latency is now measured from each frame's capture and delivery stamps");
  readDelayMs(r, "compute_latency_ms", a.compute_latency);
  readDelayMs(r, "command_latency_ms", a.command_latency);
  readDelayMs(r, "shot_delay_ms", a.shot_delay);
  r.read("feedforward_dt", a.feedforward_dt, Range::openMin(0.0, 1.0), "s");
  r.read("switch_hysteresis", a.switch_hysteresis, Range::closed(0.0, 3.2), "rad");
  r.read("max_facing_angle", a.max_facing_angle, Range::closed(0.0, 1.58), "rad");
  r.read("fire_margin", a.fire_margin, Range::closed(0.0, 0.1), "m");
  r.read("small_plate_width", a.small_plate_width, Range::openMin(0.0, 1.0), "m");
  r.read("small_plate_height", a.small_plate_height, Range::openMin(0.0, 1.0), "m");
  r.read("large_plate_width", a.large_plate_width, Range::openMin(0.0, 1.0), "m");
  r.read("large_plate_height", a.large_plate_height, Range::openMin(0.0, 1.0), "m");
}

void readStateMachine(StrictReader& r, TrackStateMachineParams& s) {
  r.read("detections_to_track", s.detections_to_track, 1, 1000);
  r.read("lost_timeout", s.lost_timeout, kPositive, "s");
  r.read("max_missed_frames", s.max_missed_frames, 1, 100000);
}

const EnumNames<int>& numberClassNames() {
  static const EnumNames<int> names = {{"sentry", 0}, {"1", 1}, {"2", 2},       {"3", 3},
                                       {"4", 4},      {"5", 5}, {"outpost", 6}, {"base", 7}};
  return names;
}

// A relative model path is relative to the file that names it.
std::string resolveBeside(const std::string& file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

// A list of distinct robot classes by name (sentry, 1-5, outpost, base), at least min_size.
void readClassList(StrictReader& r, const char* key, std::vector<int>& classes,
                   std::size_t min_size) {
  const auto v = r.take(key);
  if (!v) return;
  classes.clear();
  for (const StrictValue& e : v->asSequence(min_size, kNumberClassCount - 1)) {
    const int cls = e.asEnum(numberClassNames());
    if (std::find(classes.begin(), classes.end(), cls) != classes.end())
      r.fail(key, std::string("class ") + numberClassName(cls) + " listed twice");
    classes.push_back(cls);
  }
}

void readClassifier(StrictReader& r, ClassifierConfig& c) {
  r.read("enabled", c.enabled);
  std::string model;
  if (r.read("model", model) && !model.empty()) {
    c.model = resolveBeside(r.file(), model);
    if (!std::ifstream(c.model).good())
      r.fail("model", "expected a readable ONNX file, \"" + c.model + "\" cannot be read");
  }
  r.read("min_score", c.min_score, Range::closed(0.0, 1.0));
  readClassList(r, "priority", c.priority, 1);
  r.read("select_model", c.select_model);
  r.read("model_switch_frames", c.model_switch_frames, 1, 1000);
  PlateSizeParams& size = c.plate_size;
  readClassList(r, "large_classes", size.large_classes, 0);
  readClassList(r, "small_classes", size.small_classes, 0);
  for (const int cls : size.large_classes)
    if (std::find(size.small_classes.begin(), size.small_classes.end(), cls) !=
        size.small_classes.end())
      r.fail("small_classes", std::string("class ") + numberClassName(cls) +
                                  " is also in large_classes: expected one size per class");
  r.read("large_after_frames", size.large_after_frames, 1, 1000);
}

void readAngleDeg(StrictReader& r, const char* key, double& rad, const Range& range_deg) {
  double deg = rad / kDegToRad;
  if (r.read(key, deg, range_deg, "deg")) rad = deg * kDegToRad;
}

void readPlatePose(StrictReader& r, PlatePoseConfig& p) {
  r.read("known_pitch", p.known_pitch);
  readAngleDeg(r, "pitch_deg", p.pitch_rad, Range::closed(-45.0, 45.0));
  readAngleDeg(r, "outpost_pitch_deg", p.outpost_pitch_rad, Range::closed(-45.0, 45.0));
  r.read("keypoint_noise_px", p.keypoint_noise_px, Range::closed(0.01, 20.0), "px");
}

}  // namespace

const char* toString(EstimatorKind k) {
  return k == EstimatorKind::ArmorCv ? "armor_cv" : "spinning_robot";
}

void applyTrackerConfig(const YAML::Node& node, const std::string& file, TrackerConfig& c,
                        const std::string& key_prefix) {
  StrictReader r(node, file, key_prefix);
  r.readEnum("enemy_color", c.enemy_color,
             EnumNames<Color>{{"red", Color::Red}, {"blue", Color::Blue}});
  r.readSection("camera", [&](StrictReader& s) { readCamera(s, c.camera); });
  r.readSection("extrinsics", [&](StrictReader& s) { readExtrinsics(s, c.extrinsics); });
  r.readSection("detector", [&](StrictReader& s) { readDetector(s, c.detector); });
  r.readSection("pnp", [&](StrictReader& s) {
    s.readEnum("method", c.pnp_method,
               EnumNames<PnpMethod>{{"ippe", PnpMethod::Ippe},
                                    {"p3p", PnpMethod::P3p},
                                    {"ap3p", PnpMethod::Ap3p},
                                    {"iterative", PnpMethod::Iterative}});
  });
  r.readSection("attitude", [&](StrictReader& s) { readAttitude(s, c.attitude); });
  r.readSection("pose_history", [&](StrictReader& s) { readPoseHistory(s, c.pose_history); });
  r.readSection("measurement_noise", [&](StrictReader& s) {
    s.read("depth_noise_per_m", c.measurement_noise.depth_noise_per_m, kPositive, "1/m");
    s.read("angle_noise_rad", c.measurement_noise.angle_noise_rad, kPositive, "rad");
  });
  r.readSection("plate_pose", [&](StrictReader& s) { readPlatePose(s, c.plate_pose); });
  r.readEnum("estimator", c.estimator,
             EnumNames<EstimatorKind>{{"spinning_robot", EstimatorKind::SpinningRobot},
                                      {"armor_cv", EstimatorKind::ArmorCv}});
  r.readSection("armor_cv", [&](StrictReader& s) { readArmorCv(s, c.armor_cv); });
  r.readSection("spinning_robot", [&](StrictReader& s) { readSpinningRobot(s, c.spinning_robot); });
  r.readSection("ballistics", [&](StrictReader& s) { readBallistics(s, c.ballistics); });
  r.readSection("aim", [&](StrictReader& s) { readAim(s, c.aim); });
  r.readSection("state_machine", [&](StrictReader& s) { readStateMachine(s, c.state_machine); });
  r.readSection("classifier", [&](StrictReader& s) { readClassifier(s, c.classifier); });
  r.finish();
}

TrackerConfig loadTrackerConfig(const std::string& path) {
  TrackerConfig config;
  applyTrackerConfig(loadYamlFile(path), path, config);
  return config;
}

std::string defaultTrackerConfigPath() {
  // An installed tracker uses the copy installed beside it: BINDIR/../share/armor_tracker,
  // whatever the prefix (the .deb's /usr, /usr/local, a staging root). A build tree has no
  // such copy and uses the repository's file.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.is_absolute()) {
    std::string beside = (exe.parent_path() / TRACKER_CONFIG_FROM_BINDIR).lexically_normal();
    if (std::ifstream(beside).good()) return beside;
  }
  if (std::ifstream(TRACKER_DEFAULT_CONFIG).good()) return TRACKER_DEFAULT_CONFIG;
  return TRACKER_INSTALLED_CONFIG;
}

std::string defaultNumberModelPath() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.is_absolute()) {
    std::string beside = (exe.parent_path() / TRACKER_MODEL_FROM_BINDIR).lexically_normal();
    if (std::ifstream(beside).good()) return beside;
  }
  if (std::ifstream(TRACKER_DEFAULT_MODEL).good()) return TRACKER_DEFAULT_MODEL;
  return TRACKER_INSTALLED_MODEL;
}

std::string numberModelPath(const TrackerConfig& config) {
  return config.classifier.model.empty() ? defaultNumberModelPath() : config.classifier.model;
}

}  // namespace tracker
