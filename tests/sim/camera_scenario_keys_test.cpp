// The camera's scenario keys for the realistic model: `camera.model` and `camera.sensor`.
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "sim/run/scenario_loader.hpp"

namespace sim {
namespace {

Scenario load(const std::string& text) { return scenarioFromYaml(YAML::Load(text), "t.yaml"); }

TEST(CameraScenarioKeys, DefaultsToTheRealisticModel) {
  const Scenario s = load("name: x\n");
  EXPECT_EQ(s.camera.model, CameraSpec::Model::Realistic);
  EXPECT_DOUBLE_EQ(s.camera.sensor.led_radiance, 11.0);
  EXPECT_TRUE(s.camera.sensor.bayer);
  EXPECT_EQ(s.camera.sensor.emitter_subframes, 3);
}

TEST(CameraScenarioKeys, SensorKeysLoad) {
  const Scenario s = load(
      "camera:\n  model: simple\n  sensor: {led_radiance: 20, gain_db: 6, bayer: false,\n"
      "    row_readout_us: 12.5, emitter_subframes: 5, vignetting: 0.7,\n"
      "    crosstalk: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n");
  EXPECT_EQ(s.camera.model, CameraSpec::Model::Simple);
  EXPECT_DOUBLE_EQ(s.camera.sensor.led_radiance, 20.0);
  EXPECT_DOUBLE_EQ(s.camera.sensor.gain_db, 6.0);
  EXPECT_FALSE(s.camera.sensor.bayer);
  EXPECT_DOUBLE_EQ(s.camera.sensor.row_readout_us, 12.5);
  EXPECT_EQ(s.camera.sensor.emitter_subframes, 5);
  EXPECT_DOUBLE_EQ(s.camera.sensor.vignetting, 0.7);
  EXPECT_DOUBLE_EQ(s.camera.sensor.crosstalk[1], 0.0);
}

TEST(CameraScenarioKeys, BadValuesNameTheKey) {
  for (const char* text :
       {"camera: {model: fancy}\n", "camera: {sensor: {vignetting: 0}}\n",
        "camera: {sensor: {glow_fraction: 1}}\n", "camera: {sensor: {crosstalk: [1, 0, 0]}}\n",
        "camera: {sensor: {bloom: 1}}\n"}) {
    try {
      load(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const tracker::ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("camera."), std::string::npos) << what;
      EXPECT_NE(what.find("t.yaml"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace sim
