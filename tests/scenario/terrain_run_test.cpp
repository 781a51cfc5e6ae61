// Terrain end to end: the static 3 m robot parked across a ramp (rolled 11 deg, raised
// 0.1 m) and then spinning on a bump. The plates' ground truth follows the tilted body, so
// the tracker still detects them all, and the oracle, whose predictions rest the script on
// the same terrain, still hits; the flat run is the reference.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "../support/run_command.hpp"
#include "../support/short_run.hpp"

namespace fs = std::filesystem;

namespace {

// Slope 0.2 rising to our left (+y), the robot at its centre: rolled 11.3 deg about our line
// of sight, 0.1 m up.
const std::string kRamp =
    "--set 'arena.ramps=[{position: [3, 0], yaw: 1.5708, length: 1, width: 1, height: 0.2}]'";
// A 4 cm bump across our line of sight under the robot, spinning at 4 rad/s.
const std::string kBump =
    "--set 'arena.bumps=[{position: [3.05, 0], yaw: 1.5708, length: 1.5, width: 0.3, "
    "height: 0.04}]' --set enemy.spin.rate=4";

nlohmann::json metricsOf(const std::string& tracker, const std::string& extra,
                         const fs::path& out) {
  return test_support::shortStaticRun("--tracker " + tracker + " " + extra, out)["metrics"];
}

TEST(Terrain, TheTrackerAndTheOracleFollowATiltedRobot) {
  const fs::path dir =
      fs::temp_directory_path() / ("aimloop_terrain_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const nlohmann::json ramp = metricsOf("inproc", kRamp, dir / "ramp");
  const nlohmann::json oracle_ramp = metricsOf("oracle", kRamp, dir / "oracle_ramp");
  const nlohmann::json oracle_bump = metricsOf("oracle", kBump, dir / "oracle_bump");
  fs::remove_all(dir);
  std::printf("ramp: recall %s hits %s/%s; oracle ramp %s/%s, bump %s/%s\n",
              ramp["detect_recall"].dump().c_str(), ramp["hits"].dump().c_str(),
              ramp["shots"].dump().c_str(), oracle_ramp["hits"].dump().c_str(),
              oracle_ramp["shots"].dump().c_str(), oracle_bump["hits"].dump().c_str(),
              oracle_bump["shots"].dump().c_str());
  EXPECT_GT(ramp["detect_recall"].get<double>(), 0.95);
  EXPECT_GT(ramp["hit_rate"].get<double>(), 0.8);
  EXPECT_GT(oracle_ramp["shots"].get<double>(), 5.0);
  EXPECT_GT(oracle_ramp["hit_rate"].get<double>(), 0.9);
  EXPECT_GT(oracle_bump["shots"].get<double>(), 5.0);
  EXPECT_GT(oracle_bump["hit_rate"].get<double>(), 0.8);
}

}  // namespace
