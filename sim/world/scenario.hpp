// A scenario: everything a run needs, as plain data. The member initialisers below are
// the defaults, in one place; the YAML loader (scenario_loader.hpp) only overrides them.
// World frame: MuJoCo's, z up; our chassis starts at the origin facing +x.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "tracker/core/types.hpp"

namespace sim {

enum class RobotType { Infantry, Hero, Balance, Outpost };

// Yaw rate over time of a spinning body.
struct SpinProfile {
  enum class Kind { Constant, Sinusoidal, Reversing, Random, Evasive };
  Kind kind = Kind::Constant;
  double rate = 0.0;       // rad/s: constant rate, mean of sinusoidal, magnitude of reversing
  double amplitude = 0.0;  // rad/s: sinusoidal only
  double period = 2.0;     // s: sinusoidal period, or time between reversals
  double min_rate = 0.0;   // rad/s: random and evasive, rate (evasive: its size) drawn in
  double max_rate = 0.0;   //   [min_rate, max_rate]
  double hold = 0.5;       // s: random, how long each drawn rate is held (ramped between);
                           //   evasive, the mean hold (each drawn in [0.5, 1.5] x hold)
  double reverse_probability = 0.3;  // evasive: chance that a new rate turns the other way
  double max_accel = 20.0;           // rad/s^2: evasive, the chassis' spin-up limit
  double max_jerk = 200.0;           // rad/s^3: evasive
};

// Planar translation of a body's centre over time (world x, y).
struct TranslationProfile {
  enum class Kind { Static, ConstantVelocity, Strafe, Waypoints, Evasive };
  Kind kind = Kind::Static;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s: constant_velocity
  Eigen::Vector2d axis{0.0, 1.0};                      // strafe direction (normalised on load)
  double amplitude = 0.0;                  // m: strafe half-range; evasive, radius around the start
  double period = 2.0;                     // s: strafe period
  std::vector<Eigen::Vector2d> waypoints;  // m: visited in order after the start, each a stop
  double speed = 1.0;      // m/s: top speed (waypoints: between stops; evasive: dashes 0.3-1 x)
  bool loop = false;       // waypoints: return to start and repeat
  double hold = 0.8;       // s: evasive, mean time a dash holds its velocity
  double max_accel = 4.0;  // m/s^2: evasive and waypoints, the wheels' grip limit
  double max_jerk = 40.0;  // m/s^3: evasive
};

struct EnemySpec {
  RobotType type = RobotType::Infantry;
  tracker::Color color = tracker::Color::Red;
  int number = 3;                      // sticker number 0..8
  double r1 = 0.25;                    // m: radius of armors 0 and 2
  double r2 = 0.20;                    // m: radius of armors 1 and 3
  double dz = 0.05;                    // m: height of armors 1,3 above armors 0,2
  double armor_height = 0.15;          // m: height of armors 0,2 centres above the floor
  Eigen::Vector2d position{4.0, 0.0};  // m: start centre in world x, y
  double yaw = 0.0;                    // rad: start yaw
  SpinProfile spin{SpinProfile::Kind::Constant, 5.0};
  TranslationProfile translation;
  // m: wheel contacts' spread, length (along x) and width; unset: the type's default
  // (defaultWheelbase). The chassis rests on these on ramps and bumps (terrain.hpp).
  std::optional<Eigen::Vector2d> wheelbase;
};

// A second enemy robot (issue 13: target selection matters): a full enemy in the enemy's
// colour (`robot.color` is ignored) with its own script, plates, ground truth, hits and HP.
// Its motion draws from its own seeded stream (kSecondEnemyMotionStream in world.hpp).
struct SecondEnemySpec {
  bool enabled = false;
  EnemySpec robot = defaultRobot();

  static EnemySpec defaultRobot() {
    EnemySpec e;  // an infantry, number 4, to the left of and behind the first
    e.number = 4;
    e.position = {5.5, 1.2};
    e.spin = {SpinProfile::Kind::Constant, 6.0};
    return e;
  }
};

// The MCU's wheel odometry: our gimbal pivot's true velocity over the ground, in b-frame
// axes, plus seeded white noise, sent as ChassisVelocity messages (tracker/PROTOCOL.md).
struct OdometrySpec {
  double rate = 200.0;           // Hz; 0 sends none (an MCU of protocol version 1)
  double velocity_noise = 0.02;  // m/s, Gaussian std per axis and sample
  double latency_ms = 1.0;       // serial delivery latency
};

struct ChassisSpec {
  SpinProfile spin;                // our own chassis spin (default none)
  TranslationProfile translation;  // our own chassis motion (default static)
  OdometrySpec odometry;
};

// Open-loop gimbal script (tracker "none"): hold, or a sinusoidal sweep.
struct GimbalSpec {
  double yaw = 0.0;          // rad: initial / held yaw
  double pitch = 0.0;        // rad: initial / held pitch (positive = up)
  double pitch_min = -0.35;  // rad: joint limits
  double pitch_max = 0.60;
  double yaw_torque_limit = 3.0;     // N·m
  double pitch_torque_limit = 2.0;   // N·m
  double sweep_yaw_amplitude = 0.0;  // rad: open-loop sweep (0: hold)
  double sweep_period = 2.0;         // s
  double pivot_height = 0.40;        // m: gimbal pivot above the floor
};

// The camera model and the MJCF accept a vertical field of view in this open interval.
constexpr double kFovyMinDeg = 1.0;
constexpr double kFovyMaxDeg = 170.0;

// The physical camera's photometry (model realistic): HDR emitters, spectral crosstalk, lens
// PSF, vignetting and a Bayer sensor with shot and read noise. Values and their sources:
// docs/camera-model.md.
struct SensorSpec {
  // Emitters (geoms whose material name starts with "emit_"): radiance of an emission-1
  // emitter as a multiple of the lit scene's white at the reference exposure (2 ms, 0 dB).
  double led_radiance = 11.0;
  // Camera RGB response to the LED's primaries, rows R, G, B out; columns R, G, B in.
  std::array<double, 9> crosstalk{1.0, 0.10, 0.05, 0.04, 1.0, 0.10, 0.06, 0.15, 1.0};
  double psf_core_sigma_px = 0.8;  // lens + pixel aperture, Gaussian std
  double glow_fraction = 0.55;     // share of an emitter's energy in the wide glow
  double glow_sigma_px = 8.0;      // wide glow (veiling glare), Gaussian std
  double defocus_px = 0.0;         // extra blur of the whole image, Gaussian std (0: in focus)
  double vignetting = 0.85;        // relative illumination at the image corner (1: none)
  double full_well_e = 10000.0;    // electrons at saturation
  double read_noise_e = 6.0;       // electrons rms (at the ADC, all gains)
  double dark_offset_dn = 4.0;     // black level, DN
  double gain_db = 0.0;            // analog gain; multiplies `gain`
  bool bayer = true;               // RGGB mosaic + bilinear demosaic
  double row_readout_us = 0.0;     // rolling shutter: row-to-row delay (0: global shutter)
  int emitter_subframes = 3;       // emitter renders spread across the exposure (motion blur)
};

// The true lens against its nominal calibration (what the tracker is given): set per run from
// `calibration_error` (calibration_error.hpp), not a `camera:` key. Zero: a perfect calibration.
struct LensError {
  double focal_rel = 0.0;  // true fx, fy = nominal x (1 + focal_rel)
  Eigen::Vector2d principal_px = Eigen::Vector2d::Zero();  // true cx, cy minus nominal, px
};

struct CameraSpec {
  // simple: one render scaled by exposure and gain, Gaussian read noise, 8-bit clip.
  // realistic: the lit render plus an HDR emitter pass through `sensor` (default).
  enum class Model { Simple, Realistic };
  Model model = Model::Realistic;
  SensorSpec sensor;
  int width = 1280;
  int height = 1024;
  double fovy_deg = 40.0;  // deg, in (kFovyMinDeg, kFovyMaxDeg)
  double fps = 100.0;
  double exposure_ms = 2.0;
  double gain = 1.0;
  int blur_subframes = 1;   // >1: average this many sub-frames across the exposure
  double read_noise = 2.0;  // DN (8-bit), Gaussian std
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  // k1, k2, p1, p2, k3
  double latency_ms = 3.0;  // readout + transfer, exposure middle to delivery
  double clock_offset_ms =
      0.0;  // stamp error: camera stamp minus true mid-exposure (unknown to the tracker)
  double jitter_ms = 0.0;                    // std of delivery jitter
  double drop_rate = 0.0;                    // fraction of frames dropped
  Eigen::Vector3d offset{0.08, 0.0, 0.05};   // m: camera position on the pitch link (b-frame)
  Eigen::Vector3d mount_error_rad{0, 0, 0};  // small rotation error (roll, pitch, yaw)
  LensError lens_error;                      // true lens minus its calibration (not a key)
};

struct ImuSpec {
  double rate = 1000.0;                 // Hz
  double gyro_noise_density = 2.44e-4;  // rad/s/sqrt(Hz)
  double gyro_bias_walk = 1.0e-5;       // rad/s^2/sqrt(Hz)
  double gyro_turn_on_bias = 0.01745;   // rad/s (1 deg/s), std of the initial bias
  // The MCU firmware's boot-time gyro calibration: it averages this long at rest and
  // subtracts the mean, leaving the noise of that mean as the bias (0: the raw turn-on bias).
  double gyro_calibration_s = 2.0;      // s
  double accel_noise_density = 1.5e-3;  // m/s^2/sqrt(Hz)
  double accel_bias_walk = 1.0e-4;      // m/s^3/sqrt(Hz)
  double accel_turn_on_bias = 0.02;     // m/s^2
  double latency_ms = 1.0;              // serial delivery latency
};

// The referee's barrel heat (sim/plant/barrel_heat.hpp); heat_limit 0 is no limit.
struct BarrelHeatSpec {
  double limit = 0.0;          // heat units; the firmware never fires past it (0: off)
  double cooling_per_s = 0.0;  // heat units/s, taken off in tenths at the referee's 10 Hz
  double per_shot = 10.0;      // heat units per projectile (17 mm: 10)
};

// Our own projectiles as the armor camera sees them: fluorescent balls lit by the UV LED at
// the barrel exit, drawn as glowing spheres in the emitter pass (docs/camera-model.md).
struct TracerSpec {
  bool enabled = false;
  double radiance = 0.08;                        // relative to camera.sensor.led_radiance
  std::array<double, 3> color{0.55, 1.0, 0.25};  // r, g, b of the glow (yellow-green)
  double diameter_mm = 16.8;                     // 17 mm projectile
};

// The launcher. Every imperfection below speed_std/dispersion_mrad defaults to off (the
// ideal plant); realistic values and their sources: docs/match-launcher.md.
struct ShooterSpec {
  double speed = 23.0;           // m/s mean muzzle speed
  double speed_std = 0.3;        // m/s
  double dispersion_mrad = 2.0;  // angular std
  double max_rate = 10.0;        // shots/s
  double trigger_delay_ms = 10.0;
  double drag_k = 0.019;                        // 1/m quadratic drag
  double trigger_jitter_ms = 0.0;               // std of a seeded delay added to trigger_delay_ms
  double speed_drop_per_shot = 0.0;             // m/s the friction wheels lose per shot fired
  double speed_recovery_s = 0.1;                // s, time constant of the wheels' recovery
  double dispersion_growth_mrad_per_100 = 0.0;  // dispersion added per 100 shots of wear
  int barrel_wear_shots = 0;                    // shots the barrel had fired before the run
  BarrelHeatSpec heat;
  TracerSpec tracer;
};

// The referee's armor module: which impacts on a plate register as hits. Defaults count
// every front-face impact (the ideal sensor); docs/match-launcher.md.
struct ArmorSensorSpec {
  double min_normal_speed = 0.0;         // m/s: the impact's normal speed must exceed it
  double ricochet_incidence_deg = 90.0;  // deg from the normal above which impacts glance off
  double min_hit_interval_ms = 0.0;      // ms a module stays deaf after a registered hit
};

// The gimbal's mechanics beyond the rigid joints (sim/plant/gimbal_mechanics.hpp). Zero is
// the ideal plant.
struct MechanicsSpec {
  double torque_ripple = 0.0;        // fraction of the commanded torque, peak
  double ripple_cycles_per_rev = 8;  // ripple periods per joint revolution
  double recoil_impulse = 0.0;       // N·m·s on the pitch axis per shot (barrel lifts)
  double recoil_duration_ms = 5.0;   // ms over which the impulse acts
  double vibration_torque = 0.0;     // N·m, std of the chassis' shaking on each axis
  double vibration_hz = 30.0;        // Hz, corner of the shaking's spectrum
  // The drive between each motor and its load (sim/plant/elastic_drive.hpp): rigid while
  // drive_resonance_hz is 0. Then the motor's rotor inertia moves off the joint (its armature)
  // into the drive model.
  double drive_resonance_hz = 0.0;              // Hz, first resonance of motor + load on the drive
  double drive_damping_ratio = 0.1;             // of that resonance
  double backlash_mrad = 0.0;                   // mrad, total play of each axis' drive
  Eigen::Vector2d rotor_inertia{0.002, 0.001};  // kg·m², yaw and pitch rotors

  bool elasticDrive() const { return drive_resonance_hz > 0.0; }
};

// Timing of the PC side of the loop, modelled so that runs stay deterministic (the real
// compute time is measured and reported, never used).
struct LinkSpec {
  double compute_latency_ms = 2.0;  // frame delivery to aim command sent
  double compute_jitter_ms = 0.0;   // std of a seeded Gaussian added to it (clamped >= 0)
  double command_latency_ms = 1.0;  // serial PC -> MCU
  double serial_jitter_ms =
      0.1;  // sigma of a seeded half-normal delay added to each clock-sync message
};

// The PC's monotonic clock against the MCU's (= simulated time, which stamps the IMU):
// host = mcu * (1 + drift) + offset. The tracker must find this from the serial link.
struct HostClockSpec {
  double offset_ms = 2500.0;  // host minus MCU at MCU time 0
  double drift_ppm = 20.0;    // host clock rate error
};

// The arena's look: lighting, floor, and lights that are not the enemy's armor (for the
// detector to ignore). Emitters follow one convention with the camera model: a geom whose
// material name starts with "emit_" is a light, its material emission its radiance relative
// to the light bars' and its rgba its colour.
enum class Lighting {
  Flat,        // the original flat light: every surface mid-lit from the camera and above
  DimHall,     // a dark competition hall with the field lit from above (real match footage)
  BrightHall,  // a lab or a brightly lit hall at normal exposure
};

// Colour of a distractor light: the team colours as the scenario's robots wear them, or fixed.
enum class LightColor { Enemy, Own, Red, Blue, White };

// A bar-like LED strip on a field element (a barrier edge, a ramp): the commonest false bar.
struct LedStripSpec {
  Eigen::Vector3d position{5.0, 1.4, 0.20};  // m: strip centre, world frame
  double yaw = M_PI;                         // rad: direction its lit face looks (pi: at us)
  bool vertical = false;                     // true: stands upright (like a light bar)
  double length = 0.50;                      // m
  double width = 0.012;                      // m, across the strip
  LightColor color = LightColor::Enemy;      // field strips light in the team colours
  double radiance = 1.0;                     // relative to the light bars' radiance
};

// A video screen or a lit panel at the field side: a big bright rectangle.
struct ScreenSpec {
  bool enabled = false;
  Eigen::Vector3d position{7.0, -2.5, 1.2};  // m: screen centre, world frame
  double yaw = M_PI;                         // rad: direction its face looks
  Eigen::Vector2d size{1.6, 0.9};            // m: width, height
  double radiance = 0.3;                     // relative to the light bars' radiance
};

// A robot of our own colour standing in the field: its plates light in our colour, so a
// tracker that honours the enemy colour must ignore it.
struct OwnColorRobotSpec {
  bool enabled = false;
  Eigen::Vector2d position{3.0, -0.9};  // m: centre, world x, y
  double yaw = 0.4;                     // rad
  int number = 4;                       // sticker 0..8
};

// A field element that hides plates and stops projectiles (a barrier, the highland's edge,
// a ramp's side): a matte box standing on the floor.
struct ObstacleSpec {
  Eigen::Vector2d position{3.0, 0.0};     // m: centre of its footprint, world x, y
  double yaw = 0.0;                       // rad: direction its long side's normal looks
  Eigen::Vector3d size{1.0, 0.10, 0.30};  // m: length, thickness, height
};

// Terrain (terrain.hpp): low field features the enemy drives over, its chassis tilting with
// them. They show in the camera, hide what lies behind them and stop projectiles, as the floor.
// A ramp: a wedge rising along `yaw` from the floor to `height` over `length`, then a flat
// top of `plateau` m at that height; `position` is the centre of the slope's footprint.
struct RampSpec {
  Eigen::Vector2d position{3.0, 0.0};  // m: world x, y
  double yaw = 0.0;                    // rad: the uphill direction
  double length = 1.0;                 // m: the slope's run
  double width = 1.0;                  // m: across
  double height = 0.2;                 // m: at the top of the slope
  double plateau = 0.0;                // m: flat top beyond the slope (0: a bare wedge)
};
// A bump (a cable cover, a speed bump): a raised-cosine hump across `width`, uniform along
// `length`, peak `height` on its centre line.
struct BumpSpec {
  Eigen::Vector2d position{3.0, 0.0};  // m: centre, world x, y
  double yaw = 0.0;                    // rad: direction of its long axis
  double length = 2.0;                 // m: along the long axis
  double width = 0.3;                  // m: across, floor to floor
  double height = 0.03;                // m: peak
};

struct ArenaSpec {
  Lighting lighting = Lighting::DimHall;
  bool glossy_floor = false;       // a polished floor that mirrors the bars
  double floor_reflectance = 0.3;  // 0..1, used when glossy
  std::vector<LedStripSpec> led_strips;
  ScreenSpec screen;
  OwnColorRobotSpec own_color_robot;
  std::vector<ObstacleSpec> obstacles;
  std::vector<RampSpec> ramps;  // empty (default): a flat floor
  std::vector<BumpSpec> bumps;
};

// One `expect:` entry, e.g. hit_rate: ">= 0.8".
struct Expectation {
  std::string metric;
  std::string op;  // one of >=, <=, >, <, ==
  double value = 0.0;
};

// A calibration error drawn once per run: mean + std x N(0, 1) (docs/match-calibration.md).
struct ScalarError {
  double mean = 0.0;
  double std = 0.0;
};

// The same for a two-axis error, each axis drawn on its own with the one std.
struct AxisError {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double std = 0.0;
};

// What the robot's calibration got wrong, unknown to the tracker: the true plant differs,
// the tracker keeps its nominal values. All zero (the default): the ideal plant.
struct CalibrationErrorSpec {
  ScalarError focal_rel;             // relative focal-length error (fx and fy together)
  AxisError principal_px;            // principal-point error (x right, y down), px
  AxisError camera_barrel_mrad;      // barrel direction against the camera (yaw left, pitch up)
  ScalarError imu_camera_offset_ms;  // frame stamp minus true mid-exposure (IMU clock), ms
  ScalarError muzzle_speed_bias;     // true mean muzzle speed minus the tracker's, m/s
};

struct Scenario {
  std::string name = "unnamed";
  std::string file;  // where it was loaded from (for messages)
  uint64_t seed = 1;
  double duration = 3.0;         // s of simulated time
  double physics_rate = 1000.0;  // Hz
  EnemySpec enemy;
  SecondEnemySpec second_enemy;
  ChassisSpec chassis;
  GimbalSpec gimbal;
  CameraSpec camera;
  ImuSpec imu;
  ShooterSpec shooter;
  MechanicsSpec mechanics;
  ArmorSensorSpec armor_sensor;
  LinkSpec link;
  HostClockSpec host_clock;
  ArenaSpec arena;
  CalibrationErrorSpec calibration_error;
  YAML::Node tracker;  // overrides of tracker config keys, validated by the tracker's loader
  std::vector<Expectation> expect;
};

const char* toString(RobotType t);
const char* toString(Lighting l);

// Number of armors and their nominal pitch for a robot type.
int armorCount(RobotType t);
tracker::ArmorType armorTypeOf(RobotType t);
double armorPitchRad(RobotType t);  // +15 deg (top leaning back), outpost -15 deg
// Wheel contacts' spread (length, width), m; a balance robot stands on two wheels (length 0).
Eigen::Vector2d defaultWheelbase(RobotType t);

}  // namespace sim
