#include "sim/run/scenario_loader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <system_error>

namespace sim {
namespace {

namespace fs = std::filesystem;
using tracker::ConfigError;
using tracker::EnumNames;
using tracker::Range;
using tracker::StrictReader;
using tracker::StrictValue;

// ---- enum names ----

const EnumNames<RobotType> kRobotTypes{{"infantry", RobotType::Infantry},
                                       {"hero", RobotType::Hero},
                                       {"balance", RobotType::Balance},
                                       {"outpost", RobotType::Outpost}};
const EnumNames<tracker::Color> kColors{{"red", tracker::Color::Red},
                                        {"blue", tracker::Color::Blue}};
const EnumNames<SpinProfile::Kind> kSpinKinds{{"constant", SpinProfile::Kind::Constant},
                                              {"sinusoidal", SpinProfile::Kind::Sinusoidal},
                                              {"reversing", SpinProfile::Kind::Reversing},
                                              {"random", SpinProfile::Kind::Random},
                                              {"evasive", SpinProfile::Kind::Evasive}};
const EnumNames<TranslationProfile::Kind> kTranslationKinds{
    {"static", TranslationProfile::Kind::Static},
    {"constant_velocity", TranslationProfile::Kind::ConstantVelocity},
    {"strafe", TranslationProfile::Kind::Strafe},
    {"waypoints", TranslationProfile::Kind::Waypoints},
    {"evasive", TranslationProfile::Kind::Evasive}};

const EnumNames<Lighting> kLightings{{"flat", Lighting::Flat},
                                     {"dim_hall", Lighting::DimHall},
                                     {"bright_hall", Lighting::BrightHall}};
const EnumNames<LightColor> kLightColors{{"enemy", LightColor::Enemy},
                                         {"own", LightColor::Own},
                                         {"red", LightColor::Red},
                                         {"blue", LightColor::Blue},
                                         {"white", LightColor::White}};

// ---- shared ranges (documented in docs/scenario-format.md) ----

const Range kSpinRate = Range::closed(-50, 50);    // rad/s
const Range kPeriod = Range::closed(0.01, 600);    // s
const Range kFieldCoord = Range::closed(-50, 50);  // m
const Range kProbability = Range::closed(0, 1);
const Range kMilliseconds = Range::closed(0, 1000);
// Finite is not enough: an angle of 1e300 rad is accepted by MuJoCo and makes it unstable.
const Range kStartYaw = Range::closed(-1000, 1000);  // rad
constexpr std::size_t kMaxWaypoints = 1000;

// ---- sections ----

// A section that is written but empty (`enemy: ~`, `enemy:`) is a mistake, not "all defaults".
void readSection(StrictReader& r, const std::string& key,
                 const std::function<void(StrictReader&)>& body) {
  if (auto v = r.take(key); v && !v->node().IsMap())
    v->fail("expected a mapping, got " + tracker::describeNode(v->node()));
  r.readSection(key, body);
}

// The name ends up in the generated MJCF (an XML attribute) and in messages: printable
// characters only, none that XML would need escaped.
std::string readName(const StrictValue& v) {
  const std::string name = v.asNonEmptyString();
  constexpr std::size_t kMaxName = 200;
  if (name.size() > kMaxName)
    v.fail("expected at most " + std::to_string(kMaxName) + " characters");
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto u = static_cast<unsigned char>(name[i]);
    const bool control = u < 0x20 || u == 0x7f;
    if (control || std::strchr("\"'<>&\\", name[i]))
      v.fail("expected printable characters other than \" ' < > & \\, found " +
             (control ? "a control character" : "'" + name.substr(i, 1) + "'") + " at position " +
             std::to_string(i));
  }
  return name;
}

void readSpin(StrictReader& r, SpinProfile& s) {
  r.readEnum("kind", s.kind, kSpinKinds);
  r.read("rate", s.rate, kSpinRate, "rad/s");
  r.read("amplitude", s.amplitude, Range::closed(0, 50), "rad/s");
  r.read("period", s.period, kPeriod, "s");
  r.read("min_rate", s.min_rate, kSpinRate, "rad/s");
  r.read("max_rate", s.max_rate, kSpinRate, "rad/s");
  r.read("hold", s.hold, kPeriod, "s");
  r.read("reverse_probability", s.reverse_probability, Range::closed(0, 1));
  r.read("max_accel", s.max_accel, Range::openMin(0, 1000), "rad/s^2");
  r.read("max_jerk", s.max_jerk, Range::openMin(0, 10000), "rad/s^3");
}

void readTranslation(StrictReader& r, TranslationProfile& t) {
  r.readEnum("kind", t.kind, kTranslationKinds);
  r.read("velocity", t.velocity, Range::closed(-10, 10), "m/s");
  r.read("axis", t.axis, Range::closed(-1000, 1000));
  r.read("amplitude", t.amplitude, Range::closed(0, 10), "m");
  r.read("period", t.period, kPeriod, "s");
  if (auto list = r.take("waypoints")) {
    t.waypoints.clear();
    for (const StrictValue& point : list->asSequence(0, kMaxWaypoints))
      t.waypoints.push_back(point.asVector<2>(kFieldCoord, "m"));
  }
  r.read("speed", t.speed, Range::openMin(0, 10), "m/s");
  r.read("loop", t.loop);
  r.read("hold", t.hold, kPeriod, "s");
  r.read("max_accel", t.max_accel, Range::openMin(0, 100), "m/s^2");
  r.read("max_jerk", t.max_jerk, Range::openMin(0, 10000), "m/s^3");
}

// An enemy robot's build and script; `color` only for the first (the second wears it too).
void readRobot(StrictReader& r, EnemySpec& e, bool with_color) {
  r.readEnum("type", e.type, kRobotTypes);
  if (with_color) r.readEnum("color", e.color, kColors);
  r.read("number", e.number, 0, 8);
  // r1/r2/dz only matter for robots with armor pairs; accepted for every type.
  r.read("r1", e.r1, Range::closed(0.1, 0.6), "m");
  r.read("r2", e.r2, Range::closed(0.1, 0.6), "m");
  r.read("dz", e.dz, Range::closed(-0.3, 0.3), "m");
  r.read("armor_height", e.armor_height, Range::closed(0.05, 2.0), "m");
  r.read("position", e.position, kFieldCoord, "m");
  r.read("yaw", e.yaw, kStartYaw, "rad");
  if (auto v = r.take("wheelbase")) e.wheelbase = v->asVector<2>(Range::closed(0, 2), "m");
  readSection(r, "spin", [&](StrictReader& s) { readSpin(s, e.spin); });
  readSection(r, "translation", [&](StrictReader& s) { readTranslation(s, e.translation); });
}

void readSecondEnemy(StrictReader& r, SecondEnemySpec& s) {
  r.read("enabled", s.enabled);
  readRobot(r, s.robot, false);
}

void readOdometry(StrictReader& r, OdometrySpec& o) {
  r.read("rate", o.rate, Range::closed(0, 10000), "Hz");
  r.read("velocity_noise", o.velocity_noise, Range::closed(0, 5), "m/s");
  r.read("latency_ms", o.latency_ms, kMilliseconds, "ms");
}

void readChassis(StrictReader& r, ChassisSpec& c) {
  readSection(r, "spin", [&](StrictReader& s) { readSpin(s, c.spin); });
  readSection(r, "translation", [&](StrictReader& s) { readTranslation(s, c.translation); });
  readSection(r, "odometry", [&](StrictReader& s) { readOdometry(s, c.odometry); });
}

void readGimbal(StrictReader& r, GimbalSpec& g) {
  const Range pitch = Range::closed(-1.57, 1.57);
  r.read("yaw", g.yaw, kStartYaw, "rad");
  r.read("pitch", g.pitch, pitch, "rad");
  r.read("pitch_min", g.pitch_min, pitch, "rad");
  r.read("pitch_max", g.pitch_max, pitch, "rad");
  r.read("yaw_torque_limit", g.yaw_torque_limit, Range::openMin(0, 50), "N*m");
  r.read("pitch_torque_limit", g.pitch_torque_limit, Range::openMin(0, 50), "N*m");
  r.read("sweep_yaw_amplitude", g.sweep_yaw_amplitude, Range::closed(0, 3.15), "rad");
  r.read("sweep_period", g.sweep_period, kPeriod, "s");
  r.read("pivot_height", g.pivot_height, Range::closed(0.05, 2.0), "m");
}

const EnumNames<CameraSpec::Model> kCameraModels{{"simple", CameraSpec::Model::Simple},
                                                 {"realistic", CameraSpec::Model::Realistic}};

void readSensor(StrictReader& r, SensorSpec& s) {
  r.read("led_radiance", s.led_radiance, Range::closed(0, 1000));
  r.read("crosstalk", s.crosstalk, Range::closed(0, 2));
  r.read("psf_core_sigma_px", s.psf_core_sigma_px, Range::closed(0, 20), "px");
  r.read("glow_fraction", s.glow_fraction, Range::openMax(0, 1));
  r.read("glow_sigma_px", s.glow_sigma_px, Range::closed(0, 100), "px");
  r.read("defocus_px", s.defocus_px, Range::closed(0, 20), "px");
  r.read("vignetting", s.vignetting, Range::openMin(0, 1));
  r.read("full_well_e", s.full_well_e, Range::closed(100, 1e6), "e-");
  r.read("read_noise_e", s.read_noise_e, Range::closed(0, 1000), "e-");
  r.read("dark_offset_dn", s.dark_offset_dn, Range::openMax(0, 255), "DN");
  r.read("gain_db", s.gain_db, Range::closed(-20, 48), "dB");
  r.read("bayer", s.bayer);
  r.read("row_readout_us", s.row_readout_us, Range::closed(0, 1000), "us");
  r.read("emitter_subframes", s.emitter_subframes, 1, 64);
}

void readCamera(StrictReader& r, CameraSpec& c) {
  r.readEnum("model", c.model, kCameraModels);
  readSection(r, "sensor", [&](StrictReader& s) { readSensor(s, c.sensor); });
  r.read("width", c.width, 16, 8192);
  r.read("height", c.height, 16, 8192);
  r.read("fovy_deg", c.fovy_deg, Range::open(kFovyMinDeg, kFovyMaxDeg), "deg");
  r.read("fps", c.fps, Range::openMin(0, 1000), "Hz");
  r.read("exposure_ms", c.exposure_ms, Range::openMin(0, 1000), "ms");
  r.read("gain", c.gain, Range::openMin(0, 100));
  r.read("blur_subframes", c.blur_subframes, 1, 64);
  r.read("read_noise", c.read_noise, Range::closed(0, 255), "DN");
  r.read("distortion", c.distortion, Range::closed(-10, 10));
  r.read("latency_ms", c.latency_ms, kMilliseconds, "ms");
  r.read("clock_offset_ms", c.clock_offset_ms, Range::closed(-1000, 1000), "ms");
  r.read("jitter_ms", c.jitter_ms, Range::closed(0, 100), "ms");
  r.read("drop_rate", c.drop_rate, kProbability);
  r.read("offset", c.offset, Range::closed(-1, 1), "m");
  r.read("mount_error_rad", c.mount_error_rad, Range::closed(-0.2, 0.2), "rad");
}

void readImu(StrictReader& r, ImuSpec& i) {
  r.read("rate", i.rate, Range::closed(10, 10000), "Hz");
  r.read("gyro_noise_density", i.gyro_noise_density, Range::closed(0, 0.1), "rad/s/sqrt(Hz)");
  r.read("gyro_bias_walk", i.gyro_bias_walk, Range::closed(0, 0.1), "rad/s^2/sqrt(Hz)");
  r.read("gyro_turn_on_bias", i.gyro_turn_on_bias, Range::closed(0, 1), "rad/s");
  r.read("gyro_calibration_s", i.gyro_calibration_s, Range::closed(0, 600), "s");
  r.read("accel_noise_density", i.accel_noise_density, Range::closed(0, 1), "m/s^2/sqrt(Hz)");
  r.read("accel_bias_walk", i.accel_bias_walk, Range::closed(0, 1), "m/s^3/sqrt(Hz)");
  r.read("accel_turn_on_bias", i.accel_turn_on_bias, Range::closed(0, 5), "m/s^2");
  r.read("latency_ms", i.latency_ms, kMilliseconds, "ms");
}

void readBarrelHeat(StrictReader& r, BarrelHeatSpec& h) {
  r.read("limit", h.limit, Range::closed(0, 5000), "heat");
  r.read("cooling_per_s", h.cooling_per_s, Range::closed(0, 1000), "heat/s");
  r.read("per_shot", h.per_shot, Range::openMin(0, 1000), "heat");
}

void readTracer(StrictReader& r, TracerSpec& t) {
  r.read("enabled", t.enabled);
  // The emitter pass holds colour x radiance up to OffscreenRenderer::kEmitterScale (2).
  r.read("radiance", t.radiance, Range::openMin(0, 2));
  r.read("color", t.color, Range::closed(0, 1));
  r.read("diameter_mm", t.diameter_mm, Range::closed(1, 100), "mm");
}

void readShooter(StrictReader& r, ShooterSpec& s) {
  r.read("speed", s.speed, Range::openMin(0, 40), "m/s");
  r.read("speed_std", s.speed_std, Range::closed(0, 5), "m/s");
  r.read("dispersion_mrad", s.dispersion_mrad, Range::closed(0, 100), "mrad");
  r.read("max_rate", s.max_rate, Range::openMin(0, 50), "shots/s");
  r.read("trigger_delay_ms", s.trigger_delay_ms, kMilliseconds, "ms");
  r.read("drag_k", s.drag_k, Range::closed(0, 1), "1/m");
  r.read("trigger_jitter_ms", s.trigger_jitter_ms, Range::closed(0, 100), "ms");
  r.read("speed_drop_per_shot", s.speed_drop_per_shot, Range::closed(0, 10), "m/s");
  r.read("speed_recovery_s", s.speed_recovery_s, Range::openMin(0, 10), "s");
  r.read("dispersion_growth_mrad_per_100", s.dispersion_growth_mrad_per_100, Range::closed(0, 10),
         "mrad");
  r.read("barrel_wear_shots", s.barrel_wear_shots, 0, 1000000);
  readSection(r, "heat", [&](StrictReader& h) { readBarrelHeat(h, s.heat); });
  readSection(r, "tracer", [&](StrictReader& t) { readTracer(t, s.tracer); });
}

void readArmorSensor(StrictReader& r, ArmorSensorSpec& a) {
  r.read("min_normal_speed", a.min_normal_speed, Range::closed(0, 40), "m/s");
  r.read("ricochet_incidence_deg", a.ricochet_incidence_deg, Range::closed(0, 90), "deg");
  r.read("min_hit_interval_ms", a.min_hit_interval_ms, kMilliseconds, "ms");
}

void readMechanics(StrictReader& r, MechanicsSpec& m) {
  r.read("torque_ripple", m.torque_ripple, Range::closed(0, 0.5));
  r.read("ripple_cycles_per_rev", m.ripple_cycles_per_rev, Range::closed(1, 1000));
  r.read("recoil_impulse", m.recoil_impulse, Range::closed(0, 0.1), "N·m·s");
  r.read("recoil_duration_ms", m.recoil_duration_ms, Range::openMin(0, 100), "ms");
  r.read("vibration_torque", m.vibration_torque, Range::closed(0, 2), "N·m");
  r.read("vibration_hz", m.vibration_hz, Range::openMin(0, 500), "Hz");
  r.read("drive_resonance_hz", m.drive_resonance_hz, Range::closed(0, 200), "Hz");
  r.read("drive_damping_ratio", m.drive_damping_ratio, Range::closed(0, 2));
  r.read("backlash_mrad", m.backlash_mrad, Range::closed(0, 50), "mrad");
  r.read("rotor_inertia", m.rotor_inertia, Range::openMin(0, 0.1), "kg·m²");
}

void readLink(StrictReader& r, LinkSpec& l) {
  r.read("compute_latency_ms", l.compute_latency_ms, kMilliseconds, "ms");
  r.read("compute_jitter_ms", l.compute_jitter_ms, kMilliseconds, "ms");
  r.read("command_latency_ms", l.command_latency_ms, kMilliseconds, "ms");
  r.read("serial_jitter_ms", l.serial_jitter_ms, kMilliseconds, "ms");
}

void readHostClock(StrictReader& r, HostClockSpec& c) {
  r.read("offset_ms", c.offset_ms, Range::closed(-1e9, 1e9), "ms");
  r.read("drift_ppm", c.drift_ppm, Range::closed(-1000, 1000), "ppm");
}

// Distractor lights: up to this many strips, radiance up to 100x the bars'.
constexpr std::size_t kMaxLedStrips = 32;
constexpr std::size_t kMaxObstacles = 32;
const Range kRadiance = Range::closed(0, 100);
const Range kArenaPoint = Range::closed(-30, 30);  // m: inside the 30 x 30 m floor

void readLedStrip(StrictReader& r, LedStripSpec& l) {
  r.read("position", l.position, kArenaPoint, "m");
  r.read("yaw", l.yaw, kStartYaw, "rad");
  r.read("vertical", l.vertical);
  r.read("length", l.length, Range::closed(0.01, 20), "m");
  r.read("width", l.width, Range::closed(0.002, 0.5), "m");
  r.readEnum("color", l.color, kLightColors);
  r.read("radiance", l.radiance, kRadiance);
}

void readScreen(StrictReader& r, ScreenSpec& s) {
  r.read("enabled", s.enabled);
  r.read("position", s.position, kArenaPoint, "m");
  r.read("yaw", s.yaw, kStartYaw, "rad");
  r.read("size", s.size, Range::closed(0.05, 20), "m");
  r.read("radiance", s.radiance, kRadiance);
}

void readOwnColorRobot(StrictReader& r, OwnColorRobotSpec& o) {
  r.read("enabled", o.enabled);
  r.read("position", o.position, kFieldCoord, "m");
  r.read("yaw", o.yaw, kStartYaw, "rad");
  r.read("number", o.number, 0, 8);
}

// Terrain: low features only (a ramp up to 1 m, a bump up to 0.2 m), at most 32 of each.
constexpr std::size_t kMaxTerrainFeatures = 32;

void readRamp(StrictReader& r, RampSpec& ramp) {
  r.read("position", ramp.position, kFieldCoord, "m");
  r.read("yaw", ramp.yaw, kStartYaw, "rad");
  r.read("length", ramp.length, Range::closed(0.05, 20), "m");
  r.read("width", ramp.width, Range::closed(0.05, 20), "m");
  r.read("height", ramp.height, Range::closed(0.005, 1), "m");
  r.read("plateau", ramp.plateau, Range::closed(0, 20), "m");
}

void readBump(StrictReader& r, BumpSpec& bump) {
  r.read("position", bump.position, kFieldCoord, "m");
  r.read("yaw", bump.yaw, kStartYaw, "rad");
  r.read("length", bump.length, Range::closed(0.05, 20), "m");
  r.read("width", bump.width, Range::closed(0.02, 2), "m");
  r.read("height", bump.height, Range::closed(0.002, 0.2), "m");
}

// A list of mappings under `key`, each read by `read_item` into a fresh Spec.
template <class Spec, class ReadItem>
void readList(StrictReader& r, const std::string& key, const char* what, std::vector<Spec>& out,
              ReadItem read_item) {
  auto list = r.take(key);
  if (!list) return;
  out.clear();
  for (const StrictValue& item : list->asSequence(0, kMaxTerrainFeatures)) {
    if (!item.node().IsMap())
      item.fail(std::string("expected a mapping of ") + what + " keys, got " +
                tracker::describeNode(item.node()));
    StrictReader reader(item);
    Spec spec;
    read_item(reader, spec);
    reader.finish();
    out.push_back(spec);
  }
}

void readArena(StrictReader& r, ArenaSpec& a) {
  r.readEnum("lighting", a.lighting, kLightings);
  readSection(r, "floor", [&](StrictReader& f) {
    f.read("glossy", a.glossy_floor);
    f.read("reflectance", a.floor_reflectance, Range::closed(0, 1));
  });
  if (auto list = r.take("led_strips")) {
    a.led_strips.clear();
    for (const StrictValue& item : list->asSequence(0, kMaxLedStrips)) {
      if (!item.node().IsMap())
        item.fail("expected a mapping of strip keys, got " + tracker::describeNode(item.node()));
      StrictReader strip(item);
      LedStripSpec spec;
      readLedStrip(strip, spec);
      strip.finish();
      a.led_strips.push_back(spec);
    }
  }
  if (auto list = r.take("obstacles")) {
    a.obstacles.clear();
    for (const StrictValue& item : list->asSequence(0, kMaxObstacles)) {
      if (!item.node().IsMap())
        item.fail("expected a mapping of obstacle keys, got " + tracker::describeNode(item.node()));
      StrictReader obstacle(item);
      ObstacleSpec spec;
      obstacle.read("position", spec.position, kFieldCoord, "m");
      obstacle.read("yaw", spec.yaw, kStartYaw, "rad");
      obstacle.read("size", spec.size, Range::openMin(0, 20), "m");
      obstacle.finish();
      a.obstacles.push_back(spec);
    }
  }
  readList(r, "ramps", "ramp", a.ramps, readRamp);
  readList(r, "bumps", "bump", a.bumps, readBump);
  readSection(r, "screen", [&](StrictReader& s) { readScreen(s, a.screen); });
  readSection(r, "own_color_robot",
              [&](StrictReader& s) { readOwnColorRobot(s, a.own_color_robot); });
}

// One calibration error: {mean, std}, either or both (docs/match-calibration.md). E is
// ScalarError or AxisError; its mean is a number or a list [x, y].
template <class E>
void readError(StrictReader& r, const std::string& key, E& e, double max_mean, double max_std,
               const std::string& unit) {
  readSection(r, key, [&](StrictReader& s) {
    s.read("mean", e.mean, Range::closed(-max_mean, max_mean), unit);
    s.read("std", e.std, Range::closed(0, max_std), unit);
  });
}

// Bounds: an order of magnitude past any real calibration, short of breaking the model
// (a 10 % focal error, 100 px, 100 mrad, 100 ms, 10 m/s).
void readCalibrationError(StrictReader& r, CalibrationErrorSpec& c) {
  readError(r, "focal_rel", c.focal_rel, 0.1, 0.02, "");
  readError(r, "principal_px", c.principal_px, 100, 20, "px");
  readError(r, "camera_barrel_mrad", c.camera_barrel_mrad, 100, 20, "mrad");
  readError(r, "imu_camera_offset_ms", c.imu_camera_offset_ms, 100, 20, "ms");
  readError(r, "muzzle_speed_bias", c.muzzle_speed_bias, 10, 2, "m/s");
}

void readExpectations(StrictReader& r, std::vector<Expectation>& out) {
  out.clear();
  const std::vector<std::string> metrics = r.keys();  // take() below does not change keys()
  for (const std::string& metric : metrics)
    out.push_back(parseExpectation(*r.take(metric), metric));
}

// Strict reading of every key; the rules across keys are checked separately.
Scenario readScenarioKeys(const YAML::Node& root, const std::string& file) {
  Scenario sc;
  sc.file = file;
  StrictReader r(root, file);
  r.take("extends");  // resolved by loadScenario before this point
  if (auto name = r.take("name")) sc.name = readName(*name);
  r.read("seed", sc.seed);
  r.read("duration", sc.duration, Range::openMin(0, 600), "s");
  r.read("physics_rate", sc.physics_rate, Range::closed(100, 10000), "Hz");
  readSection(r, "enemy", [&](StrictReader& s) { readRobot(s, sc.enemy, true); });
  readSection(r, "second_enemy", [&](StrictReader& s) { readSecondEnemy(s, sc.second_enemy); });
  readSection(r, "chassis", [&](StrictReader& s) { readChassis(s, sc.chassis); });
  readSection(r, "gimbal", [&](StrictReader& s) { readGimbal(s, sc.gimbal); });
  readSection(r, "camera", [&](StrictReader& s) { readCamera(s, sc.camera); });
  readSection(r, "imu", [&](StrictReader& s) { readImu(s, sc.imu); });
  readSection(r, "shooter", [&](StrictReader& s) { readShooter(s, sc.shooter); });
  readSection(r, "mechanics", [&](StrictReader& s) { readMechanics(s, sc.mechanics); });
  readSection(r, "armor_sensor", [&](StrictReader& s) { readArmorSensor(s, sc.armor_sensor); });
  readSection(r, "link", [&](StrictReader& s) { readLink(s, sc.link); });
  readSection(r, "host_clock", [&](StrictReader& s) { readHostClock(s, sc.host_clock); });
  readSection(r, "arena", [&](StrictReader& s) { readArena(s, sc.arena); });
  readSection(r, "calibration_error",
              [&](StrictReader& s) { readCalibrationError(s, sc.calibration_error); });
  if (auto t = r.take("tracker")) {
    if (!t->node().IsMap())
      t->fail("expected a mapping of tracker config keys, got " + tracker::describeNode(t->node()));
    sc.tracker = YAML::Clone(t->node());
  }
  readSection(r, "expect", [&](StrictReader& s) { readExpectations(s, sc.expect); });
  r.finish();
  return sc;
}

// ---- rules across keys ----

[[noreturn]] void failAt(const std::string& file, const std::string& path,
                         const std::string& problem) {
  throw ConfigError(file, path, problem);
}

std::string num(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

void checkSpin(const SpinProfile& s, const std::string& file, const std::string& path) {
  const bool drawn = s.kind == SpinProfile::Kind::Random || s.kind == SpinProfile::Kind::Evasive;
  if (s.kind == SpinProfile::Kind::Evasive && s.min_rate < 0.0)
    failAt(file, path + ".min_rate",
           "must be >= 0 for kind evasive (a rate's size; reverse_probability turns it), got " +
               num(s.min_rate));
  if (drawn && s.min_rate > s.max_rate)
    failAt(file, path + ".min_rate",
           "must be <= max_rate (" + num(s.max_rate) + "), got " + num(s.min_rate));
}

void checkAndNormaliseTranslation(TranslationProfile& t, const std::string& file,
                                  const std::string& path) {
  if (t.kind == TranslationProfile::Kind::Strafe) {
    if (t.axis.norm() < 1e-9) failAt(file, path + ".axis", "must be non-zero for kind strafe");
    t.axis.normalize();
  }
  if (t.kind == TranslationProfile::Kind::Waypoints && t.waypoints.empty())
    failAt(file, path + ".waypoints", "kind waypoints needs at least one waypoint [x, y]");
  if (t.kind == TranslationProfile::Kind::Evasive && t.amplitude <= 0.0)
    failAt(file, path + ".amplitude", "must be > 0 for kind evasive (the radius it dodges in)");
}

void checkRules(Scenario& sc, const std::string& file) {
  checkSpin(sc.enemy.spin, file, "enemy.spin");
  checkSpin(sc.chassis.spin, file, "chassis.spin");
  checkAndNormaliseTranslation(sc.enemy.translation, file, "enemy.translation");
  checkSpin(sc.second_enemy.robot.spin, file, "second_enemy.spin");
  checkAndNormaliseTranslation(sc.second_enemy.robot.translation, file, "second_enemy.translation");
  checkAndNormaliseTranslation(sc.chassis.translation, file, "chassis.translation");
  const GimbalSpec& g = sc.gimbal;
  if (!(g.pitch_min < g.pitch_max))
    failAt(file, "gimbal.pitch_min",
           "must be < pitch_max (" + num(g.pitch_max) + "), got " + num(g.pitch_min));
  if (g.pitch < g.pitch_min || g.pitch > g.pitch_max)
    failAt(file, "gimbal.pitch",
           "must be within [pitch_min, pitch_max] = [" + num(g.pitch_min) + ", " +
               num(g.pitch_max) + "], got " + num(g.pitch));
  const double frame_period_ms = 1000.0 / sc.camera.fps;
  if (sc.camera.exposure_ms > frame_period_ms)
    failAt(file, "camera.exposure_ms",
           "must be <= the frame period 1000/fps = " + num(frame_period_ms) + " ms, got " +
               num(sc.camera.exposure_ms));
  if (sc.camera.fps > sc.physics_rate)
    failAt(file, "camera.fps",
           "must be <= physics_rate (" + num(sc.physics_rate) + " Hz), got " + num(sc.camera.fps));
  if (sc.chassis.odometry.rate > sc.physics_rate)
    failAt(file, "chassis.odometry.rate",
           "must be <= physics_rate (" + num(sc.physics_rate) + " Hz), got " +
               num(sc.chassis.odometry.rate));
  // Five std below the mean stays a positive muzzle speed (a draw past that is < 1e-6 likely).
  const ScalarError& bias = sc.calibration_error.muzzle_speed_bias;
  if (sc.shooter.speed + bias.mean - 5 * bias.std <= 0)
    failAt(file, "calibration_error.muzzle_speed_bias",
           "mean - 5 std must be > -shooter.speed (" + num(-sc.shooter.speed) + " m/s), got " +
               num(bias.mean - 5 * bias.std));
  if (sc.mechanics.backlash_mrad > 0.0 && !sc.mechanics.elasticDrive())
    failAt(file, "mechanics.backlash_mrad",
           "backlash needs mechanics.drive_resonance_hz > 0 (a rigid drive has no play)");
  if (sc.imu.rate > sc.physics_rate)
    failAt(file, "imu.rate",
           "must be <= physics_rate (" + num(sc.physics_rate) + " Hz), got " + num(sc.imu.rate));
}

// ---- files and extends ----

// What a top level that is not a mapping holds, without its text: the file may not be a
// scenario at all (`extends: /etc/passwd`), so its content is not echoed.
std::string describeTopLevel(const YAML::Node& root) {
  if (root.IsNull()) return "an empty document";
  return root.IsSequence() ? "a sequence" : "a scalar";
}

// An empty file is an error too: it is far more likely a mistake than a wish for all defaults.
// When the file is a parent in a chain, errors about the file as a whole name `referrer`
// and its `extends` key as well.
YAML::Node loadRoot(const std::string& path, const std::string& referrer = "") {
  const auto fail = [&](const std::string& problem) {
    if (referrer.empty()) throw ConfigError(path, "", problem);
    throw ConfigError(referrer, "extends", "\"" + path + "\": " + problem);
  };
  YAML::Node root;
  try {
    root = tracker::loadYamlFile(path);
  } catch (const ConfigError& e) {
    fail(e.problem());
  }
  if (!root.IsMap())
    fail(std::string(referrer.empty() ? "" : "not a scenario file: ") +
         "expected a mapping at the top level, got " + describeTopLevel(root));
  return root;
}

// Canonical form for cycle detection; the file is known to exist when this is called.
std::string canonicalOf(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? path : p.string();
}

std::string extendsTarget(const YAML::Node& root, const std::string& path) {
  StrictValue v(root["extends"], path, "extends");
  const std::string target = v.asNonEmptyString();
  const fs::path resolved = fs::path(path).parent_path() / target;
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec))
    v.fail("cannot open \"" + target + "\" (looked for " + resolved.string() + ")");
  return resolved.string();
}

// The merged tree of `path` and everything it extends; each file validated on its own.
YAML::Node loadMergedTree(const std::string& path, std::vector<std::string>& chain,
                          const std::string& referrer = "") {
  const std::string canonical = canonicalOf(path);
  if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
    std::string cycle;
    for (const auto& f : chain) cycle += f + " -> ";
    throw ConfigError(path, "extends", "extends cycle: " + cycle + canonical);
  }
  YAML::Node root = loadRoot(path, referrer);
  YAML::Node base;
  const YAML::Node& constRoot = root;
  if (constRoot["extends"]) {
    const std::string parent = extendsTarget(root, path);
    chain.push_back(canonical);
    base = loadMergedTree(parent, chain, path);
    chain.pop_back();
    root.remove("extends");
  }
  readScenarioKeys(root, path);  // this file's own keys, so errors name this file
  return base ? mergeYaml(base, root) : root;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

bool isKeyName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::vector<std::string> splitKeyPath(const std::string& path, const std::string& label) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part =
        path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!isKeyName(part))
      throw ConfigError(label, "",
                        "malformed key path \"" + path +
                            "\": expected names of letters, digits and _ joined by dots");
    parts.push_back(part);
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

}  // namespace

void applyOverride(YAML::Node& root, const std::string& override_text, const std::string& label) {
  const std::size_t eq = override_text.find('=');
  if (eq == std::string::npos)
    throw ConfigError(label, "", "malformed override: expected key.path=value");
  const std::string path = trim(override_text.substr(0, eq));
  const std::vector<std::string> parts = splitKeyPath(path, label);
  // extends is resolved while the files are read, before any override applies.
  if (parts.front() == "extends")
    throw ConfigError(label, "extends", "cannot be set with --set; write it in the scenario file");
  const YAML::Node value = tracker::parseYaml(override_text.substr(eq + 1), label);

  YAML::Node node = root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked = tracker::joinKeyPath(walked, parts[i]);
    const YAML::Node& constNode = node;  // const lookup: never inserts
    const YAML::Node current = constNode[parts[i]];
    if (!current || current.IsNull())
      node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    else if (!current.IsMap())
      throw ConfigError(label, walked,
                        "cannot set a key inside " + tracker::describeNode(current) +
                            ": expected a mapping here");
    const YAML::Node next = node[parts[i]];
    node.reset(next);  // reset() rebinds the handle; operator= would overwrite the value
  }
  const YAML::Node& constNode = node;
  const YAML::Node existing = constNode[parts.back()];
  node[parts.back()] = existing ? mergeYaml(existing, value) : value;
}

Expectation parseExpectation(const StrictValue& value, const std::string& metric) {
  static const char* const kOps[] = {">=", "<=", "==", ">", "<"};  // two-char ones first
  const auto bad = [&]() {
    value.fail("expected a comparison like \">= 0.8\" (operators >=, <=, >, <, ==), got " +
               tracker::describeNode(value.node()));
  };
  if (!value.node().IsScalar()) bad();
  const std::string text = trim(value.node().Scalar());
  Expectation e;
  e.metric = metric;
  for (const char* op : kOps) {
    if (text.rfind(op, 0) == 0) {
      e.op = op;
      break;
    }
  }
  if (e.op.empty()) bad();
  const std::string number = trim(text.substr(e.op.size()));
  const char* end = number.data() + number.size();
  const auto res = std::from_chars(number.data(), end, e.value);
  if (number.empty() || res.ec != std::errc() || res.ptr != end || !std::isfinite(e.value)) bad();
  return e;
}

Scenario scenarioFromYaml(const YAML::Node& root, const std::string& file) {
  Scenario sc = readScenarioKeys(root, file);
  checkRules(sc, file);
  return sc;
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::vector<std::string> chain;
  YAML::Node tree = loadMergedTree(path, chain);
  for (const std::string& text : overrides) {
    const std::string label = path + " (--set " + text + ")";
    applyOverride(tree, text, label);
    readScenarioKeys(tree, label);  // the tree was valid before, so any error is this override's
  }
  // Rules across keys run once, on the final tree, so override order does not matter.
  Scenario sc = readScenarioKeys(tree, path);
  checkRules(sc, overrides.empty() ? path : path + " (with --set overrides)");
  return sc;
}

}  // namespace sim
