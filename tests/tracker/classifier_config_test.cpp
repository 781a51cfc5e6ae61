// The tracker config's `classifier:` section, the default model path, the bad-model error
// (ConfigError naming the file and key: exit status 2 in the binaries), and which
// spinning-robot model a target class selects.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "tracker/core/strict_yaml.hpp"
#include "tracker/perception/number_classifier.hpp"
#include "tracker/pipeline/tracker.hpp"
#include "tracker/pipeline/tracker_config.hpp"

namespace {

using tracker::ConfigError;
using tracker::TrackerConfig;

TrackerConfig apply(const std::string& yaml, const std::string& file = "/cfg/test.yaml") {
  TrackerConfig c;
  tracker::applyTrackerConfig(YAML::Load(yaml), file, c);
  return c;
}

std::string errorOf(const std::string& yaml) {
  try {
    apply(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ClassifierConfig, DefaultIsOnWithTheShippedModel) {
  const TrackerConfig c = tracker::loadTrackerConfig(tracker::defaultTrackerConfigPath());
  EXPECT_TRUE(c.classifier.enabled);
  EXPECT_TRUE(c.classifier.model.empty());
  EXPECT_EQ(tracker::numberModelPath(c), tracker::defaultNumberModelPath());
  EXPECT_EQ(c.classifier.priority, (std::vector<int>{1, 3, 4, 5, 0, 2, 6, 7}));
  EXPECT_DOUBLE_EQ(c.classifier.min_score, 0.5);
  EXPECT_TRUE(c.classifier.select_model);
  EXPECT_TRUE(TrackerConfig{}.classifier.select_model);  // the struct agrees with the file
}

TEST(ClassifierConfig, PriorityByClassName) {
  const TrackerConfig c = apply("classifier: {priority: [outpost, sentry, 3], min_score: 0.7}");
  EXPECT_EQ(c.classifier.priority, (std::vector<int>{tracker::kOutpostClass, 0, 3}));
  EXPECT_DOUBLE_EQ(c.classifier.min_score, 0.7);
}

TEST(ClassifierConfig, PlateSizeByClass) {
  const TrackerConfig d = tracker::loadTrackerConfig(tracker::defaultTrackerConfigPath());
  EXPECT_EQ(d.classifier.plate_size.large_classes, (std::vector<int>{1}));
  EXPECT_EQ(d.classifier.plate_size.small_classes,
            (std::vector<int>{tracker::kSentryClass, 2, tracker::kOutpostClass}));
  EXPECT_EQ(d.classifier.plate_size.large_after_frames, 3);
  const TrackerConfig c =
      apply("classifier: {large_classes: [1, base], small_classes: [], large_after_frames: 7}");
  EXPECT_EQ(c.classifier.plate_size.large_classes, (std::vector<int>{1, tracker::kBaseClass}));
  EXPECT_TRUE(c.classifier.plate_size.small_classes.empty());
  EXPECT_EQ(c.classifier.plate_size.large_after_frames, 7);
  EXPECT_NE(errorOf("classifier: {large_classes: [1, 3], small_classes: [3]}")
                .find("classifier.small_classes"),
            std::string::npos);
  EXPECT_NE(errorOf("classifier: {large_after_frames: 0}").find("classifier.large_after_frames"),
            std::string::npos);
}

TEST(ClassifierConfig, BadValuesNameTheKey) {
  EXPECT_NE(errorOf("classifier: {priority: [3, 3]}").find("classifier.priority"),
            std::string::npos);
  EXPECT_NE(errorOf("classifier: {priority: [negative]}").find("classifier.priority[0]"),
            std::string::npos);
  EXPECT_NE(errorOf("classifier: {min_score: 1.5}").find("classifier.min_score"),
            std::string::npos);
  EXPECT_NE(errorOf("classifier: {colour: red}").find("colour"), std::string::npos);
}

TEST(ClassifierConfig, MissingModelFileIsAConfigErrorNamingKeyAndPath) {
  const std::string msg = errorOf("classifier: {model: nets/none.onnx}");
  EXPECT_NE(msg.find("classifier.model"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/cfg/nets/none.onnx"), std::string::npos) << msg;  // beside the file
}

TEST(ClassifierConfig, TrackerWithUnloadableModelThrowsConfigError) {
  TrackerConfig c;
  c.classifier.model = ::testing::TempDir() + "not_a_model.onnx";
  { std::ofstream(c.classifier.model) << "garbage"; }
  try {
    tracker::Tracker t(c);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(c.classifier.model), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("classifier.model"), std::string::npos) << e.what();
  }
  c.classifier.enabled = false;  // off: the model is never read
  EXPECT_NO_THROW(tracker::Tracker{c});
}

TEST(ClassifierModelSelection, ArmorCountPerClass) {
  using tracker::ArmorType;
  EXPECT_EQ(tracker::armorCountForClass(tracker::kOutpostClass, ArmorType::Small, 4), 3);
  EXPECT_EQ(tracker::armorCountForClass(4, ArmorType::Large, 4), 2);  // balance
  EXPECT_EQ(tracker::armorCountForClass(4, ArmorType::Small, 2), 4);
  EXPECT_EQ(tracker::armorCountForClass(1, ArmorType::Large, 2), 4);  // hero
  EXPECT_EQ(tracker::armorCountForClass(0, ArmorType::Small, 3), 4);  // sentry
  EXPECT_EQ(tracker::armorCountForClass(tracker::kBaseClass, ArmorType::Large, 3), 3);
  EXPECT_EQ(tracker::armorCountForClass(-1, ArmorType::Small, 2), 2);
}

}  // namespace
