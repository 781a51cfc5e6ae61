// Field elements (arena.obstacles) end to end: a barrier between us and a static robot at
// 3 m hides every plate (ground truth: none visible; the tracker: not one detection, not
// one shot) and stops the oracle's projectiles; the same run without it sees and hits.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "../support/run_command.hpp"
#include "../support/short_run.hpp"

namespace fs = std::filesystem;

namespace {

// 1.5 m long, 0.6 m high, 1.8 m out: above the camera's line of sight to the plates.
const std::string kBarrier =
    "--set 'arena.obstacles=[{position: [1.8, 0], size: [1.5, 0.1, 0.6]}]'";

nlohmann::json metricsOf(const std::string& tracker, const std::string& extra,
                         const fs::path& out) {
  return test_support::shortStaticRun("--tracker " + tracker + " " + extra, out)["metrics"];
}

TEST(Obstacles, ABarrierHidesThePlatesAndStopsTheProjectiles) {
  const fs::path dir =
      fs::temp_directory_path() / ("aimloop_obstacle_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const nlohmann::json open = metricsOf("inproc", "", dir / "open");
  const nlohmann::json hidden = metricsOf("inproc", kBarrier, dir / "hidden");
  const nlohmann::json oracle = metricsOf("oracle", kBarrier, dir / "oracle");
  fs::remove_all(dir);

  ASSERT_GT(open["detect_recall"].get<double>(), 0.5);
  ASSERT_GT(open["hits"].get<double>(), 5.0);
  // No plate visible in ground truth (recall has nothing to count), none detected.
  EXPECT_EQ(hidden["frames"], open["frames"]);
  EXPECT_TRUE(hidden["detect_recall"].is_null()) << hidden;
  EXPECT_TRUE(hidden["detect_precision"].is_null()) << hidden;  // not one detection
  EXPECT_EQ(hidden["shots"], 0);
  // The oracle knows where the robot is and fires; the barrier takes every projectile.
  EXPECT_GT(oracle["shots"].get<double>(), 5.0);
  EXPECT_EQ(oracle["hits"], 0);
}

}  // namespace
