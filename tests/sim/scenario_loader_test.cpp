// Scenario loading: a table of malformed inputs with the message each must give, and
// the positive paths (defaults, extends merging, --set overrides, the shipped scenarios).
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "sim/run/scenario_loader.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

// A fresh temp folder per test, removed afterwards.
class ScenarioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("scenario_loader_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

std::string loadError(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    loadScenario(path, overrides);
  } catch (const tracker::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

struct MalformedCase {
  std::string label;
  std::map<std::string, std::string> files;  // name -> content; "x.yaml" is loaded
  std::vector<std::string> overrides;
  std::vector<std::string> fragments;  // each must appear in the message
};

const std::vector<MalformedCase> kMalformed = {
    {"unknown key",
     {{"x.yaml", "enemy:\n  spinn: {rate: 5}\n"}},
     {},
     {"x.yaml: enemy: unknown key \"spinn\" (allowed: type, color,", "did you mean \"spin\"?"}},
    {"unknown top-level key",
     {{"x.yaml", "durration: 3\n"}},
     {},
     {"x.yaml: unknown key \"durration\"", "did you mean \"duration\"?"}},
    {"wrong type: scalar for mapping",
     {{"x.yaml", "enemy:\n  spin: 5\n"}},
     {},
     {"x.yaml: enemy.spin: expected a mapping, got \"5\""}},
    {"wrong type: mapping for number",
     {{"x.yaml", "camera: {fps: {a: 1}}\n"}},
     {},
     {"x.yaml: camera.fps: expected a number in (0, 1000] Hz, got a mapping"}},
    {"negative duration",
     {{"x.yaml", "duration: -1\n"}},
     {},
     {"x.yaml: duration: expected a number in (0, 600] s, got \"-1\""}},
    {"too long duration",
     {{"x.yaml", "duration: 601\n"}},
     {},
     {"x.yaml: duration:", "got \"601\""}},
    {"out of range fovy",
     {{"x.yaml", "camera:\n  fovy_deg: 200\n"}},
     {},
     {"x.yaml: camera.fovy_deg: expected a number in (1, 170) deg, got \"200\""}},
    {"out of range radius",
     {{"x.yaml", "enemy: {r1: 0.05}\n"}},
     {},
     {"x.yaml: enemy.r1: expected a number in [0.1, 0.6] m, got \"0.05\""}},
    {"probability above 1",
     {{"x.yaml", "camera: {drop_rate: 1.5}\n"}},
     {},
     {"x.yaml: camera.drop_rate: expected a number in [0, 1], got \"1.5\""}},
    {"host clock drift out of range",
     {{"x.yaml", "host_clock: {drift_ppm: 5000}\n"}},
     {},
     {"x.yaml: host_clock.drift_ppm: expected a number in [-1000, 1000] ppm, got \"5000\""}},
    {"unknown host clock key",
     {{"x.yaml", "host_clock: {offset_s: 2}\n"}},
     {},
     {"x.yaml: host_clock: unknown key \"offset_s\" (allowed: offset_ms, drift_ppm)"}},
    {"negative serial jitter",
     {{"x.yaml", "link: {serial_jitter_ms: -0.1}\n"}},
     {},
     {"x.yaml: link.serial_jitter_ms: expected a number in [0, 1000] ms, got \"-0.1\""}},
    {"negative trigger jitter",
     {{"x.yaml", "shooter: {trigger_jitter_ms: -1}\n"}},
     {},
     {"x.yaml: shooter.trigger_jitter_ms: expected a number in [0, 100] ms, got \"-1\""}},
    {"zero wheel recovery time",
     {{"x.yaml", "shooter: {speed_drop_per_shot: 0.3, speed_recovery_s: 0}\n"}},
     {},
     {"x.yaml: shooter.speed_recovery_s: expected a number in (0, 10] s, got \"0\""}},
    {"fractional wear count",
     {{"x.yaml", "shooter: {barrel_wear_shots: 10.5}\n"}},
     {},
     {"x.yaml: shooter.barrel_wear_shots: expected an integer in [0, 1000000], got \"10.5\""}},
    {"negative heat limit",
     {{"x.yaml", "shooter: {heat: {limit: -50}}\n"}},
     {},
     {"x.yaml: shooter.heat.limit: expected a number in [0, 5000] heat, got \"-50\""}},
    {"unknown heat key",
     {{"x.yaml", "shooter: {heat: {heat_limit: 50}}\n"}},
     {},
     {"x.yaml: shooter.heat: unknown key \"heat_limit\" (allowed: limit, cooling_per_s, "
      "per_shot)"}},
    {"zero heat per shot",
     {{"x.yaml", "shooter: {heat: {per_shot: 0}}\n"}},
     {},
     {"x.yaml: shooter.heat.per_shot: expected a number in (0, 1000] heat, got \"0\""}},
    {"tracer radiance over the emitter pass's range",
     {{"x.yaml", "shooter: {tracer: {enabled: true, radiance: 5}}\n"}},
     {},
     {"x.yaml: shooter.tracer.radiance: expected a number in (0, 2], got \"5\""}},
    {"tracer colour component over 1",
     {{"x.yaml", "shooter: {tracer: {color: [0.5, 1.5, 0.2]}}\n"}},
     {},
     {"x.yaml: shooter.tracer.color"}},
    {"ricochet angle over 90",
     {{"x.yaml", "armor_sensor: {ricochet_incidence_deg: 120}\n"}},
     {},
     {"x.yaml: armor_sensor.ricochet_incidence_deg: expected a number in [0, 90] deg, got "
      "\"120\""}},
    {"negative min normal speed",
     {{"x.yaml", "armor_sensor: {min_normal_speed: -3}\n"}},
     {},
     {"x.yaml: armor_sensor.min_normal_speed: expected a number in [0, 40] m/s, got \"-3\""}},
    {"armor sensor as a scalar",
     {{"x.yaml", "armor_sensor: 50\n"}},
     {},
     {"x.yaml: armor_sensor: expected a mapping, got \"50\""}},
    {"unknown armor sensor key",
     {{"x.yaml", "armor_sensor: {min_interval_ms: 50}\n"}},
     {},
     {"x.yaml: armor_sensor: unknown key \"min_interval_ms\" (allowed: min_normal_speed, "
      "ricochet_incidence_deg, min_hit_interval_ms)"}},
    {"integer out of range",
     {{"x.yaml", "camera: {width: 8}\n"}},
     {},
     {"x.yaml: camera.width: expected an integer in [16, 8192], got \"8\""}},
    {"non-integer",
     {{"x.yaml", "enemy: {number: 2.5}\n"}},
     {},
     {"x.yaml: enemy.number: expected an integer in [0, 8], got \"2.5\""}},
    {"negative seed",
     {{"x.yaml", "seed: -3\n"}},
     {},
     {"x.yaml: seed: expected an integer in [0, "}},
    {"bad enum",
     {{"x.yaml", "enemy: {type: tank}\n"}},
     {},
     {"x.yaml: enemy.type: expected one of infantry, hero, balance, outpost, got \"tank\""}},
    {"bad spin kind",
     {{"x.yaml", "enemy: {spin: {kind: wobbly}}\n"}},
     {},
     {"x.yaml: enemy.spin.kind: expected one of constant, sinusoidal, reversing, random"}},
    {"bad bool",
     {{"x.yaml", "enemy: {translation: {loop: maybe}}\n"}},
     {},
     {"x.yaml: enemy.translation.loop: expected true or false, got \"maybe\""}},
    {"wrong vector size",
     {{"x.yaml", "enemy: {position: [1, 2, 3]}\n"}},
     {},
     {"x.yaml: enemy.position: expected a sequence of 2 elements, got 3"}},
    {"bad vector element",
     {{"x.yaml", "camera: {distortion: [0, 0, x, 0, 0]}\n"}},
     {},
     {"x.yaml: camera.distortion[2]: expected a number in [-10, 10], got \"x\""}},
    {"bad waypoint",
     {{"x.yaml", "enemy: {translation: {waypoints: [[1, 2], [3]]}}\n"}},
     {},
     {"x.yaml: enemy.translation.waypoints[1]: expected a sequence of 2 elements, got 1"}},
    {"empty name", {{"x.yaml", "name: ''\n"}}, {}, {"x.yaml: name: expected a non-empty string"}},
    {"tracker not a mapping",
     {{"x.yaml", "tracker: 5\n"}},
     {},
     {"x.yaml: tracker: expected a mapping of tracker config keys, got \"5\""}},
    {"top level not a mapping",
     {{"x.yaml", "- a\n- b\n"}},
     {},
     {"x.yaml: expected a mapping at the top level, got a sequence"}},
    {"empty file",
     {{"x.yaml", ""}},
     {},
     {"x.yaml: expected a mapping at the top level, got an empty document"}},
    {"comments only",
     {{"x.yaml", "# nothing\n"}},
     {},
     {"x.yaml: expected a mapping at the top level"}},
    {"top level a scalar",
     {{"x.yaml", "smoke\n"}},
     {},
     {"x.yaml: expected a mapping at the top level, got a scalar"}},
    {"null section",
     {{"x.yaml", "enemy: ~\n"}},
     {},
     {"x.yaml: enemy: expected a mapping, got nothing (null)"}},
    {"section without a value",
     {{"x.yaml", "camera:\n"}},
     {},
     {"x.yaml: camera: expected a mapping, got nothing"}},
    {"null nested section",
     {{"x.yaml", "enemy: {spin: ~}\n"}},
     {},
     {"x.yaml: enemy.spin: expected a mapping"}},
    {"null tracker section",
     {{"x.yaml", "tracker: ~\n"}},
     {},
     {"x.yaml: tracker: expected a mapping"}},
    {"null expect section", {{"x.yaml", "expect:\n"}}, {}, {"x.yaml: expect: expected a mapping"}},
    {"null section by --set",
     {{"x.yaml", "seed: 1\n"}},
     {"enemy=~"},
     {"x.yaml (--set enemy=~): enemy: expected a mapping, got nothing (null)"}},
    {"name with a quote",
     {{"x.yaml", "name: 'a\"b'\n"}},
     {},
     {"x.yaml: name: expected printable characters", "'\"' at position 1"}},
    {"name with a NUL byte",
     {{"x.yaml", "name: \"ab\\0\"\n"}},
     {},
     {"x.yaml: name:", "a control character at position 2"}},
    {"name with a newline",
     {{"x.yaml", "name: \"a\\nb\"\n"}},
     {},
     {"x.yaml: name:", "a control character"}},
    {"name with markup", {{"x.yaml", "name: a<b>\n"}}, {}, {"x.yaml: name:", "'<'"}},
    {"absurd enemy yaw",
     {{"x.yaml", "enemy: {yaw: 1e300}\n"}},
     {},
     {"x.yaml: enemy.yaw: expected a number in [-1000, 1000] rad, got \"1e300\""}},
    {"absurd gimbal yaw",
     {{"x.yaml", "gimbal: {yaw: -1e12}\n"}},
     {},
     {"x.yaml: gimbal.yaw: expected a number in [-1000, 1000]"}},
    {"fovy the renderer cannot do",
     {{"x.yaml", "camera: {fovy_deg: 170.5}\n"}},
     {},
     {"x.yaml: camera.fovy_deg: expected a number in (1, 170) deg, got \"170.5\""}},
    {"extends by --set",
     {{"x.yaml", "seed: 1\n"}, {"y.yaml", "seed: 2\n"}},
     {"extends=y.yaml"},
     {"x.yaml (--set extends=y.yaml): extends: cannot be set with --set"}},
    {"extends a directory",
     {{"x.yaml", "extends: sub\n"}, {"sub/a.yaml", "seed: 1\n"}},
     {},
     {"x.yaml: extends: cannot open \"sub\""}},
    {"extends an empty file",
     {{"x.yaml", "extends: y.yaml\n"}, {"y.yaml", ""}},
     {},
     {"x.yaml: extends: \"",
      "y.yaml\": not a scenario file: expected a mapping at the top level, got an empty document"}},
    {"extends a file with a syntax error",
     {{"x.yaml", "extends: y.yaml\n"}, {"y.yaml", "a: [1\n"}},
     {},
     {"x.yaml: extends: \"", "y.yaml\": YAML syntax error at line"}},
    {"duplicate key", {{"x.yaml", "seed: 1\nseed: 2\n"}}, {}, {"x.yaml: seed: duplicate key"}},
    {"YAML syntax error",
     {{"x.yaml", "name: a\nenemy: [1, 2\n"}},
     {},
     {"x.yaml: YAML syntax error at line", "column"}},
    {"missing file", {}, {}, {"x.yaml: cannot open file"}},
    {"bad extends target",
     {{"x.yaml", "extends: missing.yaml\n"}},
     {},
     {"x.yaml: extends: cannot open \"missing.yaml\""}},
    {"extends not a string",
     {{"x.yaml", "extends: [a.yaml]\n"}},
     {},
     {"x.yaml: extends: expected a non-empty string, got a sequence"}},
    {"extends cycle",
     {{"x.yaml", "extends: y.yaml\n"}, {"y.yaml", "extends: x.yaml\n"}},
     {},
     {"x.yaml: extends: extends cycle:", "y.yaml ->"}},
    {"self extends", {{"x.yaml", "extends: x.yaml\n"}}, {}, {"x.yaml: extends: extends cycle:"}},
    {"error in the extended file names that file",
     {{"x.yaml", "extends: sub/base.yaml\n"}, {"sub/base.yaml", "camera: {fps: -5}\n"}},
     {},
     {"sub/base.yaml: camera.fps: expected a number in (0, 1000] Hz, got \"-5\""}},
    {"malformed --set (no =)",
     {{"x.yaml", "seed: 1\n"}},
     {"enemy.spin.rate"},
     {"x.yaml (--set enemy.spin.rate): malformed override: expected key.path=value"}},
    {"malformed --set (empty path part)",
     {{"x.yaml", "seed: 1\n"}},
     {"enemy..rate=5"},
     {"(--set enemy..rate=5): malformed key path \"enemy..rate\""}},
    {"malformed --set (bad YAML value)",
     {{"x.yaml", "seed: 1\n"}},
     {"camera.distortion=[0.1, 0"},
     {"(--set camera.distortion=[0.1, 0): YAML syntax error"}},
    {"unknown --set path",
     {{"x.yaml", "seed: 1\n"}},
     {"enemy.spinn.rate=5"},
     {"x.yaml (--set enemy.spinn.rate=5): enemy: unknown key \"spinn\""}},
    {"bad --set value",
     {{"x.yaml", "seed: 1\n"}},
     {"enemy.spin.rate=fast"},
     {"x.yaml (--set enemy.spin.rate=fast): enemy.spin.rate: expected a number in [-50, 50] rad/s, "
      "got \"fast\""}},
    {"--set through a scalar",
     {{"x.yaml", "enemy: {type: hero}\n"}},
     {"enemy.type.size=1"},
     {"(--set enemy.type.size=1): enemy.type: cannot set a key inside \"hero\""}},
    {"bad expect operator",
     {{"x.yaml", "expect:\n  hit_rate: \"=> 0.8\"\n"}},
     {},
     {"x.yaml: expect.hit_rate: expected a comparison like \">= 0.8\"", "got \"=> 0.8\""}},
    {"bad expect number",
     {{"x.yaml", "expect: {hit_rate: \">= 0.8x\"}\n"}},
     {},
     {"x.yaml: expect.hit_rate: expected a comparison", "got \">= 0.8x\""}},
    {"expect without operator",
     {{"x.yaml", "expect: {hit_rate: 0.8}\n"}},
     {},
     {"x.yaml: expect.hit_rate: expected a comparison"}},
    {"pitch_min not below pitch_max",
     {{"x.yaml", "gimbal: {pitch_min: 0.5, pitch_max: 0.2}\n"}},
     {},
     {"x.yaml: gimbal.pitch_min: must be < pitch_max (0.2), got 0.5"}},
    {"random spin min_rate above max_rate",
     {{"x.yaml", "enemy: {spin: {kind: random, min_rate: 9, max_rate: 3}}\n"}},
     {},
     {"x.yaml: enemy.spin.min_rate: must be <= max_rate (3), got 9"}},
    {"evasive spin with a negative min_rate",
     {{"x.yaml", "enemy: {spin: {kind: evasive, min_rate: -2, max_rate: 3}}\n"}},
     {},
     {"x.yaml: enemy.spin.min_rate: must be >= 0 for kind evasive", "got -2"}},
    {"evasive spin without a jerk limit",
     {{"x.yaml", "enemy: {spin: {kind: evasive, max_jerk: 0}}\n"}},
     {},
     {"x.yaml: enemy.spin.max_jerk: expected a number in (0, 10000] rad/s^3"}},
    {"evasive translation without a radius",
     {{"x.yaml", "enemy: {translation: {kind: evasive, speed: 2}}\n"}},
     {},
     {"x.yaml: enemy.translation.amplitude: must be > 0 for kind evasive"}},
    {"obstacle with no height",
     {{"x.yaml", "arena: {obstacles: [{size: [1, 0.1, 0]}]}\n"}},
     {},
     {"x.yaml: arena.obstacles[0].size", "expected a number in (0, 20] m"}},
    {"obstacle with an unknown key",
     {{"x.yaml", "arena: {obstacles: [{position: [1, 0], hieght: 2}]}\n"}},
     {},
     {"x.yaml: arena.obstacles[0]: unknown key \"hieght\""}},
    {"ramp with no height",
     {{"x.yaml", "arena: {ramps: [{position: [2, 0], height: 0}]}\n"}},
     {},
     {"x.yaml: arena.ramps[0].height", "expected a number in [0.005, 1] m"}},
    {"bump with an unknown key",
     {{"x.yaml", "arena: {bumps: [{width: 0.3, hieght: 0.03}]}\n"}},
     {},
     {"x.yaml: arena.bumps[0]: unknown key \"hieght\""}},
    {"bump too high",
     {{"x.yaml", "arena: {bumps: [{height: 0.5}]}\n"}},
     {},
     {"x.yaml: arena.bumps[0].height", "expected a number in [0.002, 0.2] m"}},
    {"ramps not a list of mappings",
     {{"x.yaml", "arena: {ramps: [3]}\n"}},
     {},
     {"x.yaml: arena.ramps[0]", "expected a mapping of ramp keys"}},
    {"wheelbase with one number",
     {{"x.yaml", "enemy: {wheelbase: [0.4]}\n"}},
     {},
     {"x.yaml: enemy.wheelbase"}},
    {"negative recoil",
     {{"x.yaml", "mechanics: {recoil_impulse: -0.001}\n"}},
     {},
     {"x.yaml: mechanics.recoil_impulse: expected a number in [0, 0.1] N·m·s"}},
    {"backlash on a rigid drive",
     {{"x.yaml", "mechanics: {backlash_mrad: 1}\n"}},
     {},
     {"x.yaml: mechanics.backlash_mrad: backlash needs mechanics.drive_resonance_hz > 0"}},
    {"strafe with zero axis",
     {{"x.yaml", "chassis: {translation: {kind: strafe, axis: [0, 0]}}\n"}},
     {},
     {"x.yaml: chassis.translation.axis: must be non-zero for kind strafe"}},
    {"odometry faster than physics",
     {{"x.yaml", "chassis: {odometry: {rate: 2000}}\n"}},
     {},
     {"x.yaml: chassis.odometry.rate: must be <= physics_rate (1000 Hz), got 2000"}},
    {"negative odometry noise",
     {{"x.yaml", "chassis: {odometry: {velocity_noise: -0.1}}\n"}},
     {},
     {"x.yaml: chassis.odometry.velocity_noise: expected a number in [0, 5] m/s"}},
    {"waypoints kind without waypoints",
     {{"x.yaml", "enemy: {translation: {kind: waypoints}}\n"}},
     {},
     {"x.yaml: enemy.translation.waypoints: kind waypoints needs at least one waypoint"}},
    {"exposure longer than the frame period",
     {{"x.yaml", "camera: {fps: 200, exposure_ms: 6}\n"}},
     {},
     {"x.yaml: camera.exposure_ms: must be <= the frame period 1000/fps = 5 ms, got 6"}},
    {"calibration error: unknown key in a factor",
     {{"x.yaml", "calibration_error:\n  focal_rel: {sd: 0.003}\n"}},
     {},
     {"x.yaml: calibration_error.focal_rel: unknown key \"sd\" (allowed: mean, std)"}},
    {"calibration error: unknown factor",
     {{"x.yaml", "calibration_error: {focal_rl: {std: 0.003}}\n"}},
     {},
     {"x.yaml: calibration_error: unknown key \"focal_rl\"", "did you mean \"focal_rel\"?"}},
    {"calibration error: a bare number for a factor",
     {{"x.yaml", "calibration_error: {camera_barrel_mrad: 5}\n"}},
     {},
     {"x.yaml: calibration_error.camera_barrel_mrad: expected a mapping, got \"5\""}},
    {"calibration error: negative std",
     {{"x.yaml", "calibration_error: {imu_camera_offset_ms: {std: -1}}\n"}},
     {},
     {"x.yaml: calibration_error.imu_camera_offset_ms.std: expected a number in [0, 20] ms"}},
    {"calibration error: one number for a two-axis mean",
     {{"x.yaml", "calibration_error: {principal_px: {mean: 2}}\n"}},
     {},
     {"x.yaml: calibration_error.principal_px.mean:", "px"}},
    {"calibration error: focal error out of range",
     {{"x.yaml", "calibration_error: {focal_rel: {mean: 0.5}}\n"}},
     {},
     {"x.yaml: calibration_error.focal_rel.mean: expected a number in [-0.1, 0.1], got \"0.5\""}},
    {"calibration error: muzzle speed bias that could stop the projectile",
     {{"x.yaml",
       "shooter: {speed: 8}\ncalibration_error: {muzzle_speed_bias: {mean: -5, std: 1}}\n"}},
     {},
     {"x.yaml: calibration_error.muzzle_speed_bias: mean - 5 std must be > -shooter.speed (-8 "
      "m/s), got -10"}},
    {"cross-key rule broken by an override",
     {{"x.yaml", "seed: 1\n"}},
     {"camera.fps=1000"},
     {"x.yaml (with --set overrides): camera.exposure_ms: must be <= the frame period"}},
};

TEST_F(ScenarioFiles, MalformedScenariosGivePreciseMessages) {
  ASSERT_GE(kMalformed.size(), 15u);
  for (const MalformedCase& c : kMalformed) {
    SetUp();  // clean folder per case
    for (const auto& [name, text] : c.files) write(name, text);
    const std::string msg = loadError(path("x.yaml"), c.overrides);
    for (const std::string& fragment : c.fragments)
      EXPECT_THAT(msg, HasSubstr(fragment)) << "case: " << c.label;
  }
}

TEST_F(ScenarioFiles, FileWithOneKeyGivesTheStructDefaultsForTheRest) {
  const Scenario sc = loadScenario(write("minimal.yaml", "seed: 1\n"));
  const Scenario def;
  EXPECT_EQ(sc.file, path("minimal.yaml"));
  EXPECT_EQ(sc.name, def.name);
  EXPECT_EQ(sc.seed, def.seed);
  EXPECT_EQ(sc.duration, def.duration);
  EXPECT_EQ(sc.enemy.r1, def.enemy.r1);
  EXPECT_EQ(sc.enemy.spin.rate, def.enemy.spin.rate);
  EXPECT_EQ(sc.enemy.position, def.enemy.position);
  EXPECT_EQ(sc.camera.width, def.camera.width);
  EXPECT_EQ(sc.camera.distortion, def.camera.distortion);
  EXPECT_EQ(sc.imu.gyro_noise_density, def.imu.gyro_noise_density);
  EXPECT_EQ(sc.shooter.drag_k, def.shooter.drag_k);
  // The launcher's and the armor sensor's factors are off by default (the ideal plant).
  EXPECT_EQ(sc.shooter.trigger_jitter_ms, 0.0);
  EXPECT_EQ(sc.shooter.speed_drop_per_shot, 0.0);
  EXPECT_EQ(sc.shooter.dispersion_growth_mrad_per_100, 0.0);
  EXPECT_EQ(sc.shooter.heat.limit, 0.0);
  EXPECT_EQ(sc.armor_sensor.min_normal_speed, 0.0);
  EXPECT_EQ(sc.armor_sensor.ricochet_incidence_deg, 90.0);
  EXPECT_EQ(sc.armor_sensor.min_hit_interval_ms, 0.0);
  EXPECT_TRUE(sc.expect.empty());
  EXPECT_FALSE(sc.tracker.IsDefined() && !sc.tracker.IsNull());
}

TEST_F(ScenarioFiles, DirectoryIsNotAnEmptyScenario) {
  fs::create_directories(dir_ / "d.yaml");
  EXPECT_EQ(loadError(path("d.yaml")), path("d.yaml") + ": is a directory, expected a YAML file");
}

// A file that is not YAML mapping (here: /etc/passwd-like text) is named, from the file that
// extends it, without echoing its content.
TEST_F(ScenarioFiles, ExtendsOfANonScenarioFileNamesTheReferrerAndHidesTheContent) {
  write("secret.txt", "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1::/usr/sbin:/bin/sh\n");
  write("x.yaml", "extends: secret.txt\n");
  const std::string msg = loadError(path("x.yaml"));
  EXPECT_THAT(msg, HasSubstr(path("x.yaml") + ": extends: \"" + path("secret.txt") +
                             "\": not a scenario file"));
  EXPECT_THAT(msg, HasSubstr("got a scalar"));
  EXPECT_THAT(msg, Not(HasSubstr("root")));
  EXPECT_THAT(msg, Not(HasSubstr("bin")));
}

TEST_F(ScenarioFiles, ReadsEveryKindOfValue) {
  const Scenario sc = loadScenario(write("full.yaml", R"(
name: full
seed: 18446744073709551615
enemy:
  type: outpost
  color: blue
  spin: {kind: random, min_rate: 2, max_rate: 8, hold: 0.25}
  translation:
    kind: waypoints
    waypoints: [[5, 1], [5, -1]]
    speed: 1.5
    loop: true
chassis:
  translation: {kind: strafe, axis: [3, 4], amplitude: 0.3}
camera: {distortion: [0.1, -0.05, 0.001, 0, 0.02], offset: [0.1, 0, 0.04]}
shooter:
  trigger_jitter_ms: 1.5
  speed_drop_per_shot: 0.3
  speed_recovery_s: 0.08
  dispersion_growth_mrad_per_100: 0.1
  barrel_wear_shots: 5000
  heat: {limit: 200, cooling_per_s: 40, per_shot: 10}
armor_sensor: {min_normal_speed: 8, ricochet_incidence_deg: 70, min_hit_interval_ms: 50}
calibration_error:
  focal_rel: {std: 0.003}
  principal_px: {mean: [1.5, -2], std: 1}
  camera_barrel_mrad: {mean: [5, 0]}
  imu_camera_offset_ms: {mean: 1, std: 0.5}
  muzzle_speed_bias: {std: 0.4}
tracker: {detector: {binary_threshold: 90}}
expect:
  hit_rate: ">= 0.8"
  yaw_error_rms_mrad: "<=12.5"
  kills: "== 1"
  bias: " < -1e-3 "
)"));
  EXPECT_EQ(sc.name, "full");
  EXPECT_EQ(sc.seed, 18446744073709551615ull);
  EXPECT_EQ(sc.enemy.type, RobotType::Outpost);
  EXPECT_EQ(sc.enemy.color, tracker::Color::Blue);
  EXPECT_EQ(sc.enemy.spin.kind, SpinProfile::Kind::Random);
  EXPECT_EQ(sc.enemy.spin.hold, 0.25);
  ASSERT_EQ(sc.enemy.translation.waypoints.size(), 2u);
  EXPECT_EQ(sc.enemy.translation.waypoints[1], Eigen::Vector2d(5, -1));
  EXPECT_TRUE(sc.enemy.translation.loop);
  EXPECT_NEAR((sc.chassis.translation.axis - Eigen::Vector2d(0.6, 0.8)).norm(), 0.0, 1e-15);
  EXPECT_EQ(sc.camera.distortion[4], 0.02);
  EXPECT_EQ(sc.camera.offset, Eigen::Vector3d(0.1, 0, 0.04));
  EXPECT_EQ(sc.shooter.trigger_jitter_ms, 1.5);
  EXPECT_EQ(sc.shooter.speed_drop_per_shot, 0.3);
  EXPECT_EQ(sc.shooter.speed_recovery_s, 0.08);
  EXPECT_EQ(sc.shooter.dispersion_growth_mrad_per_100, 0.1);
  EXPECT_EQ(sc.shooter.barrel_wear_shots, 5000);
  EXPECT_EQ(sc.shooter.heat.limit, 200.0);
  EXPECT_EQ(sc.shooter.heat.cooling_per_s, 40.0);
  EXPECT_EQ(sc.shooter.heat.per_shot, 10.0);
  EXPECT_EQ(sc.armor_sensor.min_normal_speed, 8.0);
  EXPECT_EQ(sc.armor_sensor.ricochet_incidence_deg, 70.0);
  EXPECT_EQ(sc.armor_sensor.min_hit_interval_ms, 50.0);
  const CalibrationErrorSpec& cal = sc.calibration_error;
  EXPECT_EQ(cal.focal_rel.mean, 0.0);
  EXPECT_EQ(cal.focal_rel.std, 0.003);
  EXPECT_EQ(cal.principal_px.mean, Eigen::Vector2d(1.5, -2));
  EXPECT_EQ(cal.principal_px.std, 1.0);
  EXPECT_EQ(cal.camera_barrel_mrad.mean, Eigen::Vector2d(5, 0));
  EXPECT_EQ(cal.camera_barrel_mrad.std, 0.0);
  EXPECT_EQ(cal.imu_camera_offset_ms.mean, 1.0);
  EXPECT_EQ(cal.imu_camera_offset_ms.std, 0.5);
  EXPECT_EQ(cal.muzzle_speed_bias.std, 0.4);
  EXPECT_EQ(sc.tracker["detector"]["binary_threshold"].as<int>(), 90);
  ASSERT_EQ(sc.expect.size(), 4u);  // in file order
  EXPECT_EQ(sc.expect[0].metric, "hit_rate");
  EXPECT_EQ(sc.expect[0].op, ">=");
  EXPECT_EQ(sc.expect[0].value, 0.8);
  EXPECT_EQ(sc.expect[1].op, "<=");
  EXPECT_EQ(sc.expect[1].value, 12.5);
  EXPECT_EQ(sc.expect[2].op, "==");
  EXPECT_EQ(sc.expect[3].metric, "bias");
  EXPECT_EQ(sc.expect[3].op, "<");
  EXPECT_EQ(sc.expect[3].value, -1e-3);
}

TEST_F(ScenarioFiles, ExtendsChainMergesDeeplyAndTheExtendingFileWins) {
  write("common/grand.yaml",
        "name: grand\nseed: 5\nenemy: {r1: 0.3, r2: 0.3, spin: {rate: 2, period: 4}}\n"
        "camera: {distortion: [0.1, 0.1, 0.1, 0.1, 0.1]}\nexpect: {hit_rate: \">= 0.5\"}\n");
  write("common/parent.yaml",
        "extends: grand.yaml\nname: parent\nenemy: {r2: 0.22, spin: {rate: 3}}\n"
        "camera: {distortion: [0, 0, 0, 0, 0.3]}\n");
  const std::string child =
      write("suite/child.yaml",
            "extends: ../common/parent.yaml\nenemy: {spin: {kind: sinusoidal}}\n"
            "expect: {kills: \">= 1\", hit_rate: \">= 0.7\"}\n");
  const Scenario sc = loadScenario(child);
  EXPECT_EQ(sc.name, "parent");  // parent over grand, child silent
  EXPECT_EQ(sc.seed, 5u);        // only grand sets it
  EXPECT_EQ(sc.enemy.r1, 0.3);   // sibling keys survive the merge
  EXPECT_EQ(sc.enemy.r2, 0.22);
  EXPECT_EQ(sc.enemy.spin.rate, 3.0);
  EXPECT_EQ(sc.enemy.spin.period, 4.0);
  EXPECT_EQ(sc.enemy.spin.kind, SpinProfile::Kind::Sinusoidal);
  EXPECT_EQ(sc.camera.distortion, (std::array<double, 5>{0, 0, 0, 0, 0.3}));  // sequences replace
  ASSERT_EQ(sc.expect.size(), 2u);
  EXPECT_EQ(sc.expect[0].metric, "hit_rate");  // base order, child's value
  EXPECT_EQ(sc.expect[0].value, 0.7);
  EXPECT_EQ(sc.expect[1].metric, "kills");
  EXPECT_EQ(sc.file, child);
}

TEST_F(ScenarioFiles, SetOverridesApplyInOrderAfterMerging) {
  write("base.yaml", "enemy: {spin: {rate: 5, period: 3}}\n");
  const std::string x = write("x.yaml", "extends: base.yaml\nenemy: {spin: {rate: 6}}\n");
  const Scenario sc = loadScenario(
      x, {"enemy.spin.rate=7", "camera.distortion=[0.1,0,0,0,0]", "duration = 2.5",
          "enemy.spin.rate=8", "chassis.spin.rate=1.5", "tracker.aim.lead_s=0.01",
          "enemy.translation={kind: strafe, axis: [0, 2]}", "expect.hit_rate='>= 0.9'"});
  EXPECT_EQ(sc.enemy.spin.rate, 8.0);    // the last --set wins
  EXPECT_EQ(sc.enemy.spin.period, 3.0);  // untouched keys stay
  EXPECT_EQ(sc.camera.distortion[0], 0.1);
  EXPECT_EQ(sc.duration, 2.5);
  EXPECT_EQ(sc.chassis.spin.rate, 1.5);  // creates the section
  EXPECT_EQ(sc.tracker["aim"]["lead_s"].as<double>(), 0.01);
  EXPECT_EQ(sc.enemy.translation.kind, TranslationProfile::Kind::Strafe);
  EXPECT_EQ(sc.enemy.translation.axis, Eigen::Vector2d(0, 1));
  ASSERT_EQ(sc.expect.size(), 1u);
  EXPECT_EQ(sc.expect[0].value, 0.9);
}

// The tracers budget factor's override and its opposite reach the scenario.
TEST_F(ScenarioFiles, TracerKeysReadAndSetOverride) {
  const std::string x = write("x.yaml", "shooter: {tracer: {enabled: true, diameter_mm: 42.5}}\n");
  EXPECT_TRUE(loadScenario(x).shooter.tracer.enabled);
  EXPECT_EQ(loadScenario(x).shooter.tracer.diameter_mm, 42.5);
  EXPECT_FALSE(loadScenario(x, {"shooter.tracer.enabled=false"}).shooter.tracer.enabled);
  EXPECT_FALSE(Scenario().shooter.tracer.enabled);  // off by default
}

TEST_F(ScenarioFiles, TerrainKeysAndTheBudgetsEmptyListOverrides) {
  const std::string x = write("x.yaml",
                              "enemy: {type: hero}\n"
                              "arena:\n"
                              "  ramps: [{position: [2, 1], yaw: 0.5, length: 1.2, width: 0.8,\n"
                              "           height: 0.25, plateau: 0.4}]\n"
                              "  bumps: [{position: [3, 0], yaw: 1.5, length: 2, width: 0.25,\n"
                              "           height: 0.04}, {}]\n");
  const Scenario sc = loadScenario(x);
  ASSERT_EQ(sc.arena.ramps.size(), 1u);
  const RampSpec& r = sc.arena.ramps[0];
  EXPECT_EQ(r.position, Eigen::Vector2d(2, 1));
  EXPECT_EQ(r.yaw, 0.5);
  EXPECT_EQ(r.length, 1.2);
  EXPECT_EQ(r.width, 0.8);
  EXPECT_EQ(r.height, 0.25);
  EXPECT_EQ(r.plateau, 0.4);
  ASSERT_EQ(sc.arena.bumps.size(), 2u);
  EXPECT_EQ(sc.arena.bumps[0].width, 0.25);
  EXPECT_EQ(sc.arena.bumps[0].height, 0.04);
  EXPECT_EQ(sc.arena.bumps[1].height, BumpSpec{}.height);  // an empty entry: the defaults
  EXPECT_FALSE(sc.enemy.wheelbase.has_value());            // the type's default applies
  const Scenario flat =
      loadScenario(x, {"arena.ramps=[]", "arena.bumps=[]", "enemy.wheelbase=[0.45, 0.35]"});
  EXPECT_TRUE(flat.arena.ramps.empty());
  EXPECT_TRUE(flat.arena.bumps.empty());
  EXPECT_EQ(flat.enemy.wheelbase.value(), Eigen::Vector2d(0.45, 0.35));
  EXPECT_TRUE(loadScenario(write("y.yaml", "seed: 2\n")).arena.ramps.empty());  // default: flat
}

TEST_F(ScenarioFiles, CrossKeyRulesDoNotDependOnOverrideOrder) {
  const std::string x = write("x.yaml", "camera: {fps: 100, exposure_ms: 2}\n");
  EXPECT_EQ(loadScenario(x, {"camera.fps=1000", "camera.exposure_ms=0.5"}).camera.fps, 1000.0);
  EXPECT_EQ(loadScenario(x, {"camera.exposure_ms=0.5", "camera.fps=1000"}).camera.fps, 1000.0);
}

TEST_F(ScenarioFiles, ExtendedFileMayBreakCrossRulesTheExtendingFileFixes) {
  // Cross-key rules apply to the merged result, not to each file alone.
  write("base.yaml", "enemy: {spin: {kind: random, min_rate: 4, max_rate: 6}}\n");
  const std::string x = write("x.yaml", "extends: base.yaml\nenemy: {spin: {min_rate: 5}}\n");
  const Scenario sc = loadScenario(x);
  EXPECT_EQ(sc.enemy.spin.min_rate, 5.0);
  EXPECT_EQ(sc.enemy.spin.max_rate, 6.0);
}

TEST_F(ScenarioFiles, LoadingIsDeterministic) {
  const std::string x = write("x.yaml", "seed: 9\nenemy: {spin: {rate: 3.3}}\n");
  const Scenario a = loadScenario(x), b = loadScenario(x);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.enemy.spin.rate, b.enemy.spin.rate);
}

TEST(ShippedScenarios, SmokeLoadsWithTheIntendedMotion) {
  const std::string smoke = std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/smoke.yaml";
  const Scenario sc = loadScenario(smoke);
  EXPECT_EQ(sc.name, "smoke");
  EXPECT_EQ(sc.file, smoke);
  EXPECT_EQ(sc.enemy.type, RobotType::Infantry);
  EXPECT_EQ(sc.enemy.spin.kind, SpinProfile::Kind::Constant);
  EXPECT_NEAR(sc.enemy.spin.rate, 5.0, 0.5);
  EXPECT_EQ(sc.enemy.translation.kind, TranslationProfile::Kind::Strafe);
  EXPECT_NEAR(sc.enemy.translation.axis.norm(), 1.0, 1e-12);
  // Strafing keeps the enemy 3-4 m away.
  const Eigen::Vector2d p = sc.enemy.position, a = sc.enemy.translation.axis;
  const double amp = sc.enemy.translation.amplitude;
  for (double s : {-1.0, 0.0, 1.0}) {
    const double d = (p + a * amp * s).norm();
    EXPECT_GE(d, 3.0);
    EXPECT_LE(d, 4.0);
  }
  EXPECT_NEAR(sc.duration, 3.0, 0.5);
  EXPECT_EQ(sc.camera.fps, 100.0);  // inherited from base.yaml
}

TEST(ShippedScenarios, BaseLoads) {
  const Scenario sc = loadScenario(std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/base.yaml");
  EXPECT_EQ(sc.name, "base");
}

}  // namespace
}  // namespace sim
