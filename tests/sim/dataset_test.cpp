// `aimloop dataset`: SJTU four-point label lines, deterministic output, labels that agree with
// the ground truth's projection, and bad input (exit status 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::runCommand;

std::string aimloop() { return std::string(AIMLOOP_BIN_DIR) + "/aimloop"; }

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A red infantry "3" standing at 3 m, facing us: one plate, right in front.
fs::path writeScenario(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path path = dir / "front.yaml";
  std::ofstream(path) << "extends: " << AIMLOOP_SOURCE_DIR << "/scenarios/base.yaml\n"
                      << "name: front\nduration: 0.2\n"
                      << "enemy: {position: [3.0, 0.0], spin: {kind: constant, rate: 0.0}}\n"
                      << "camera: {fps: 50.0}\n";
  return path;
}

TEST(DatasetCommand, WritesDeterministicLabelsAndCrops) {
  const fs::path dir = fs::path(::testing::TempDir()) / "aimloop_dataset_test";
  fs::remove_all(dir);
  const fs::path scenario = writeScenario(dir);
  for (const char* out : {"a", "b"}) {
    const auto o = runCommand(aimloop() + " dataset " + scenario.string() + " --out " +
                              (dir / out).string() + " --every 2 --quiet");
    ASSERT_EQ(o.status, 0) << o.output;
  }
  EXPECT_EQ(readFile(dir / "a/crops.csv"), readFile(dir / "b/crops.csv"));
  const fs::path label = dir / "a/labels/front_s1_00004.txt";
  ASSERT_TRUE(fs::exists(label));
  EXPECT_EQ(readFile(label), readFile(dir / "b/labels/front_s1_00004.txt"));
  EXPECT_TRUE(fs::exists(dir / "a/images/front_s1_00004.png"));

  // One plate, class red (1) x 9 + 3, centred: the enemy stands on the optical axis's
  // vertical plane, 0.25 m below the camera (pivot 0.40 m, plate 0.15 m) at 3 - 0.25 m.
  std::istringstream line(readFile(label));
  int cls = -1;
  double v[8];
  line >> cls;
  for (double& x : v) line >> x;
  EXPECT_EQ(cls, 12);
  const double u_centre = 0.25 * (v[0] + v[2] + v[4] + v[6]);
  const double width = 0.5 * (v[4] + v[6] - v[0] - v[2]);  // normalised bar spacing
  EXPECT_NEAR(u_centre, 0.5, 0.01);
  // 135 mm at ~2.75 m seen by fx = 1406.8 px (fovy 40 deg at 1024 px): ~69 px of 1280.
  EXPECT_NEAR(width * 1280, 1406.8 * 0.135 / 2.75, 4.0);
  EXPECT_LT(v[0], v[4]);  // TL left of BR
  EXPECT_LT(v[1], v[3]);  // top above bottom
  std::string rest;
  EXPECT_FALSE(std::getline(line, rest) && rest.find_first_not_of(" \n") != std::string::npos);
}

TEST(DatasetCommand, MissingScenarioIsBadInput) {
  const auto o = runCommand(aimloop() + " dataset /no/such/scenario.yaml --out " +
                            ::testing::TempDir() + "aimloop_dataset_bad");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("/no/such/scenario.yaml"), std::string::npos) << o.output;
}

}  // namespace
