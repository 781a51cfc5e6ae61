// A short closed-loop run of the static 3 m scenario through the aimloop binary, with extra
// command-line options (the scenario tests' `--set` variations of one known target).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace test_support {

// Runs 1.5 s of scenarios/regression/static_3m.yaml with `extra` into `out` and returns its
// result.json (discarded, is_discarded(), when none was written).
inline nlohmann::json shortStaticRun(const std::string& extra, const std::filesystem::path& out) {
  const std::string aimloop = std::string(AIMLOOP_BIN_DIR) + "/aimloop";
  const std::string scenario =
      std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/regression/static_3m.yaml";
  const Outcome o = runCommand(aimloop + " run " + scenario + " --quiet --set duration=1.5 " +
                               extra + " --out " + out.string());
  EXPECT_TRUE(o.status == 0 || o.status == 1) << o.output;  // 1: the file's own bounds fail
  std::ifstream in(out / "result.json");
  std::stringstream s;
  s << in.rdbuf();
  return nlohmann::json::parse(s.str(), nullptr, false);
}

}  // namespace test_support
