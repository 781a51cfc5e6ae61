// Sweep folders that were tampered with: the result.json validator rule by rule (a valid
// result accepted, each corruption rejected naming the key), unreadable files named, and a
// tiny real sweep (2 oracle runs of 0.5 s) with one result edited to 999 hits of 6 shots and
// another replaced by a folder: resuming redoes both and ends equal to a clean sweep, the
// progress never passes 100 %, and `aimloop merge` of a corrupted folder exits 2 naming it.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "../support/run_command.hpp"

#include "sim/run/runner.hpp"
#include "sim/sweep/merge.hpp"
#include "sim/sweep/result_check.hpp"
#include "sim/sweep/runner.hpp"
#include "sim/sweep/spec.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using State = sim::ResultFileCheck::State;

namespace {

// ---------------------------------------------------------------------------------------
// The validator, on a hand-made plan: one point, an inproc variant that overrides the
// estimator and an oracle variant.

sim::SweepPlan handPlan() {
  sim::SweepPlan plan;
  plan.definition.base = "scenarios/sweeps/tiny.yaml";
  plan.definition.variants = {{"armor_cv", "inproc", {"tracker.estimator=armor_cv"}},
                              {"oracle", "oracle", {}}};
  plan.base_seed = 1;
  plan.keys = {"enemy.spin.rate"};
  plan.points = 1;
  plan.jobs = {{"p00000-r0-v0", 0, 0, 0, {"6"}, 1234}, {"p00000-r0-v1", 0, 0, 1, {"6"}, 1234}};
  return plan;
}

// What `aimloop run` writes for job 0: 6 shots, 3 of them hits.
nlohmann::json validResult() {
  nlohmann::json shots = nlohmann::json::array();
  for (int i = 0; i < 6; ++i)
    shots.push_back({{"t_exit", 0.1 * i}, {"t_end", 0.1 * i + 0.05}, {"hit", i % 2 == 0}});
  return {{"scenario", "sweep_tiny"},
          {"file", "scenarios/sweeps/tiny.yaml"},
          {"seed", 1234},
          {"tracker", "inproc"},
          {"estimator", "armor_cv"},
          {"passed", true},
          {"metrics",
           {{"frames", 50},
            {"sim_seconds", 0.5},
            {"shots", 6},
            {"hits", 3},
            {"hit_rate", 0.5},
            {"aim_error_rms_mrad", 4.25},
            {"aim_error_p95_mrad", 7.5},
            {"track_pos_rms_mm", 12.0},
            {"detect_recall", 0.9},
            {"detect_precision", 1.0},
            {"keypoint_rms_px", 0.75},
            {"pnp_pos_rms_mm", 30.0},
            {"pnp_normal_rms_deg", 4.0},
            {"attitude_rms_deg", 0.25},
            {"clock_map_error_max_us", nullptr},
            {"time_to_kill_s", nullptr},
            {"hits_rejected", 0},
            {"shots_refused_heat", 0},
            {"hits_second_enemy", nullptr},
            {"time_to_kill_second_s", nullptr},
            {"target_switches", nullptr},
            {"track_share_second_enemy", nullptr}}},
          {"expectations", nlohmann::json::array()},
          {"shots", shots}};
}

std::string problemOf(const nlohmann::json& result, int job = 0) {
  const sim::SweepPlan plan = handPlan();
  return sim::resultProblem(result, plan, plan.jobs[static_cast<std::size_t>(job)]);
}

TEST(ResultCheck, AcceptsWhatARunWrites) {
  EXPECT_EQ(problemOf(validResult()), "");
  // Every metric but the counts and sim_seconds may be null (nothing to measure).
  nlohmann::json r = validResult();
  for (const char* name : {"aim_error_rms_mrad", "aim_error_p95_mrad", "track_pos_rms_mm",
                           "detect_recall", "detect_precision", "keypoint_rms_px", "pnp_pos_rms_mm",
                           "pnp_normal_rms_deg", "attitude_rms_deg"})
    r["metrics"][name] = nullptr;
  EXPECT_EQ(problemOf(r), "");
  // No shots: hit_rate null, an empty list.
  nlohmann::json none = validResult();
  none["metrics"]["shots"] = 0;
  none["metrics"]["hits"] = 0;
  none["metrics"]["hit_rate"] = nullptr;
  none["shots"] = nlohmann::json::array();
  EXPECT_EQ(problemOf(none), "");
  // All hits; rates at the ends of [0, 1].
  nlohmann::json all = validResult();
  for (auto& shot : all["shots"]) shot["hit"] = true;
  all["metrics"]["hits"] = 6;
  all["metrics"]["hit_rate"] = 1.0;
  all["metrics"]["detect_recall"] = 0.0;
  EXPECT_EQ(problemOf(all), "");
  // hit_rate as printed: within 1e-9 of hits / shots.
  nlohmann::json third = validResult();
  third["shots"][1]["hit"] = true;
  third["shots"][2]["hit"] = false;
  third["shots"][4]["hit"] = false;
  third["metrics"]["hits"] = 2;
  third["metrics"]["hit_rate"] = 0.333333333333;
  EXPECT_EQ(problemOf(third), "");
  // The oracle variant has no estimator to override: whatever it reports is fine.
  nlohmann::json oracle = validResult();
  oracle["tracker"] = "oracle";
  oracle["estimator"] = "spinning_robot";
  EXPECT_EQ(problemOf(oracle, 1), "");
}

struct Corruption {
  const char* what;
  std::function<void(nlohmann::json&)> apply;
  const char* message;  // must appear in the problem
};

TEST(ResultCheck, RejectsEachCorruptionNamingTheKey) {
  const std::vector<Corruption> cases = {
      {"999 hits of 6 shots", [](nlohmann::json& r) { r["metrics"]["hits"] = 999; },
       "metrics.hits: 999 is more than metrics.shots (6)"},
      {"7 hits of 6 shots", [](nlohmann::json& r) { r["metrics"]["hits"] = 7; },
       "metrics.hits: 7 is more"},
      {"negative hits", [](nlohmann::json& r) { r["metrics"]["hits"] = -1; },
       "metrics.hits: a count cannot be negative"},
      {"negative frames", [](nlohmann::json& r) { r["metrics"]["frames"] = -50; },
       "metrics.frames: a count"},
      {"fractional shots", [](nlohmann::json& r) { r["metrics"]["shots"] = 6.5; },
       "metrics.shots: expected a count"},
      {"shots as a float", [](nlohmann::json& r) { r["metrics"]["shots"] = 6.0; },
       "metrics.shots: expected a count"},
      {"null hits", [](nlohmann::json& r) { r["metrics"]["hits"] = nullptr; },
       "metrics.hits: expected a count"},
      {"hit rate 166.5", [](nlohmann::json& r) { r["metrics"]["hit_rate"] = 166.5; },
       "metrics.hit_rate: 166.5 is not metrics.hits / metrics.shots (3 / 6 = 0.5)"},
      {"hit rate not hits / shots", [](nlohmann::json& r) { r["metrics"]["hit_rate"] = 0.6; },
       "metrics.hit_rate: 0.6 is not metrics.hits / metrics.shots (3 / 6 = 0.5)"},
      {"hit rate 2e-9 off", [](nlohmann::json& r) { r["metrics"]["hit_rate"] = 0.5 + 2e-9; },
       "metrics.hit_rate"},
      {"hit rate null with shots", [](nlohmann::json& r) { r["metrics"]["hit_rate"] = nullptr; },
       "metrics.hit_rate"},
      {"hit rate with no shots",
       [](nlohmann::json& r) {
         r["metrics"]["shots"] = 0;
         r["metrics"]["hits"] = 0;
         r["metrics"]["hit_rate"] = 0.0;
         r["shots"] = nlohmann::json::array();
       },
       "metrics.hit_rate: expected null with no shots"},
      {"recall above 1", [](nlohmann::json& r) { r["metrics"]["detect_recall"] = 1.5; },
       "metrics.detect_recall: a rate must lie in [0, 1], got 1.5"},
      {"second enemy's share above 1",
       [](nlohmann::json& r) { r["metrics"]["track_share_second_enemy"] = 1.25; },
       "metrics.track_share_second_enemy: a rate must lie in [0, 1], got 1.25"},
      {"negative precision", [](nlohmann::json& r) { r["metrics"]["detect_precision"] = -0.1; },
       "metrics.detect_precision: expected a number >= 0"},
      {"negative aim error", [](nlohmann::json& r) { r["metrics"]["aim_error_rms_mrad"] = -4.0; },
       "metrics.aim_error_rms_mrad: expected a number >= 0"},
      {"aim error as text", [](nlohmann::json& r) { r["metrics"]["aim_error_rms_mrad"] = "big"; },
       "metrics.aim_error_rms_mrad: expected a number or null, got \"big\""},
      {"null sim_seconds", [](nlohmann::json& r) { r["metrics"]["sim_seconds"] = nullptr; },
       "metrics.sim_seconds"},
      {"shots list one short", [](nlohmann::json& r) { r["shots"].erase(r["shots"].size() - 1); },
       "shots: 5 entries, but metrics.shots is 6"},
      {"shots list one long",
       [](nlohmann::json& r) {
         r["shots"].push_back({{"hit", false}});
       },
       "shots: 7 entries, but metrics.shots is 6"},
      {"a shot without hit", [](nlohmann::json& r) { r["shots"][2].erase("hit"); },
       "shots[2]: expected an object"},
      {"a shot as a number", [](nlohmann::json& r) { r["shots"][4] = 1; }, "shots[4]"},
      {"logged hits disagree", [](nlohmann::json& r) { r["shots"][1]["hit"] = true; },
       "shots: 4 entries are hits, but metrics.hits is 3"},
      {"other seed", [](nlohmann::json& r) { r["seed"] = 99; },
       "seed: 99 is not the seed of job p00000-r0-v0 (1234)"},
      {"seed as text", [](nlohmann::json& r) { r["seed"] = "1234"; },
       "seed: expected an unsigned integer"},
      {"negative seed", [](nlohmann::json& r) { r["seed"] = -1234; },
       "seed: expected an unsigned integer"},
      {"other link", [](nlohmann::json& r) { r["tracker"] = "oracle"; },
       "tracker: \"oracle\" is not the link"},
      {"other estimator", [](nlohmann::json& r) { r["estimator"] = "spinning_robot"; },
       "estimator: \"spinning_robot\" is not the job's tracker.estimator (\"armor_cv\")"},
      {"passed as text", [](nlohmann::json& r) { r["passed"] = "yes"; },
       "passed: expected true or false"},
      {"scenario as a number", [](nlohmann::json& r) { r["scenario"] = 3; },
       "scenario: expected a string"},
      {"metrics as a list", [](nlohmann::json& r) { r["metrics"] = nlohmann::json::array(); },
       "metrics: expected an object"},
      {"shots as an object", [](nlohmann::json& r) { r["shots"] = nlohmann::json::object(); },
       "shots: expected a list"},
      {"not an object",
       [](nlohmann::json& r) {
         r = nlohmann::json::array({1, 2});
       },
       "expected a JSON object"},
  };
  for (const Corruption& c : cases) {
    nlohmann::json r = validResult();
    c.apply(r);
    EXPECT_THAT(problemOf(r), HasSubstr(c.message)) << c.what;
  }
  for (const char* key :
       {"scenario", "seed", "passed", "tracker", "estimator", "metrics", "shots"}) {
    nlohmann::json r = validResult();
    r.erase(key);
    EXPECT_EQ(problemOf(r), std::string(key) + ": missing");
  }
  for (const std::string& name : sim::metricNames()) {
    nlohmann::json r = validResult();
    r["metrics"].erase(name);
    EXPECT_EQ(problemOf(r), "metrics." + name + ": missing");
  }
  // Just inside the tolerance passes; the valid result of job 0 is not job 1's (other link).
  nlohmann::json close = validResult();
  close["metrics"]["hit_rate"] = 0.5 + 5e-10;
  EXPECT_EQ(problemOf(close), "");
  EXPECT_THAT(problemOf(validResult(), 1),
              HasSubstr("tracker: \"inproc\" is not the link of variant oracle"));
}

class ResultFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aimloop_result_check_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(dir_);
  }
  void write(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  }
  sim::ResultFileCheck check(const fs::path& path) {
    return sim::checkResultFile(path.string(), plan_, plan_.jobs[0]);
  }

  fs::path dir_;
  sim::SweepPlan plan_ = handPlan();
};

TEST_F(ResultFileTest, ReadsValidMissingAndNamesWhatCannotBeRead) {
  EXPECT_EQ(check(dir_ / "none.json").state, State::kMissing);

  write(dir_ / "valid.json", validResult().dump(2));
  const sim::ResultFileCheck valid = check(dir_ / "valid.json");
  EXPECT_EQ(valid.state, State::kValid) << valid.problem;
  EXPECT_EQ(valid.result, validResult());

  fs::create_directory(dir_ / "folder.json");
  const sim::ResultFileCheck folder = check(dir_ / "folder.json");
  EXPECT_EQ(folder.state, State::kInvalid);
  EXPECT_EQ(folder.problem, "is a directory, not a file");

  write(dir_ / "garbage.json", "{\"seed\": 1234, \"metrics\": ");
  const sim::ResultFileCheck garbage = check(dir_ / "garbage.json");
  EXPECT_EQ(garbage.state, State::kInvalid);
  EXPECT_THAT(garbage.problem, HasSubstr("not JSON"));

  write(dir_ / "empty.json", "");
  EXPECT_THAT(check(dir_ / "empty.json").problem, HasSubstr("not JSON"));

  nlohmann::json edited = validResult();
  edited["metrics"]["hits"] = 999;
  write(dir_ / "edited.json", edited.dump());
  const sim::ResultFileCheck bad = check(dir_ / "edited.json");
  EXPECT_EQ(bad.state, State::kInvalid);
  EXPECT_THAT(bad.problem, HasSubstr("metrics.hits: 999"));
  EXPECT_TRUE(bad.result.is_null()) << "an invalid result must not be handed out";
}

TEST_F(ResultFileTest, NamesPermissionDenied) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  write(dir_ / "locked.json", validResult().dump());
  fs::permissions(dir_ / "locked.json", fs::perms::none);
  const sim::ResultFileCheck locked = check(dir_ / "locked.json");
  EXPECT_EQ(locked.state, State::kInvalid);
  EXPECT_THAT(locked.problem, HasSubstr("Permission denied"));
}

// ---------------------------------------------------------------------------------------
// End to end: a real sweep of 2 runs, corrupted and resumed.

const std::string kAimloop = std::string(AIMLOOP_BIN_DIR) + "/aimloop";
const std::string kTinyBase = std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/sweeps/tiny.yaml";
// The oracle shoots within the tiny base's 0.5 s, so both runs have shots and hits.
const std::string kSweepArgs = " --tracker oracle --grid enemy.spin.rate=0,6 --jobs 2";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string sweepCommand(const fs::path& out, const std::string& extra = " --quiet") {
  return kAimloop + " sweep " + kTinyBase + kSweepArgs + " --out " + out.string() + extra;
}

void expectRatesInUnitInterval(const nlohmann::json& summary) {
  for (const char* group : {"by_variant", "by_point"})
    for (const auto& row : summary.at(group)) {
      ASSERT_TRUE(row.at("hit_rate").is_number()) << row;
      EXPECT_GE(row.at("hit_rate").get<double>(), 0.0) << row;
      EXPECT_LE(row.at("hit_rate").get<double>(), 1.0) << row;
      EXPECT_LE(row.at("hits").get<double>(), row.at("shots").get<double>()) << row;
      // The rate lies inside its own 95 % interval.
      EXPECT_LE(row.at("hit_rate_ci95").at(0).get<double>(), row.at("hit_rate").get<double>());
      EXPECT_GE(row.at("hit_rate_ci95").at(1).get<double>(), row.at("hit_rate").get<double>());
    }
}

TEST(CorruptedSweep, ResumeRedoesInvalidResultsAndMergeNamesThem) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "closed-loop runs are too slow under sanitizers";
#endif
  const fs::path root =
      fs::temp_directory_path() / ("aimloop_corrupted_sweep_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path clean = root / "clean", dir = root / "corrupted";
  const sim::ResultFileCheck::State valid = State::kValid;

  const test_support::Outcome first = test_support::runCommand(sweepCommand(clean));
  ASSERT_EQ(first.status, 0) << first.output;
  const std::string clean_summary = readFile(clean / "summary.json");
  const nlohmann::json clean_json = nlohmann::json::parse(clean_summary);
  ASSERT_EQ(clean_json.at("runs_done"), 2);
  expectRatesInUnitInterval(clean_json);
  ASSERT_GT(clean_json.at("by_variant").at(0).at("shots").get<double>(), 0.0)
      << "the oracle did not shoot";

  // One result edited to 999 hits of 6 shots, another replaced by a folder.
  fs::copy(clean, dir, fs::copy_options::recursive);
  const fs::path edited = dir / "points" / "p00000-r0-v0" / "result.json";
  const fs::path folder = dir / "points" / "p00001-r0-v0" / "result.json";
  nlohmann::json result = nlohmann::json::parse(readFile(edited));
  result["metrics"]["shots"] = 6;
  result["metrics"]["hits"] = 999;
  result["metrics"]["hit_rate"] = 999.0 / 6.0;
  std::ofstream(edited, std::ios::binary) << result.dump(2);
  fs::remove(folder);
  fs::create_directories(folder / "inside");

  // Merge refuses such a folder, naming the file and the problem.
  const test_support::Outcome merged = test_support::runCommand(
      kAimloop + " merge " + dir.string() + " --out " + (root / "merged").string());
  EXPECT_EQ(merged.status, 2) << merged.output;
  EXPECT_THAT(merged.output, HasSubstr(edited.string()));
  EXPECT_THAT(merged.output, HasSubstr("metrics.hits"));
  EXPECT_THAT(merged.output, Not(HasSubstr("basic_filebuf")));
  EXPECT_FALSE(fs::exists(root / "merged" / "summary.json"));
  // A folder alone, and text that is not JSON, are named too.
  const fs::path only_folder = root / "only_folder", not_json = root / "not_json";
  fs::copy(clean, only_folder, fs::copy_options::recursive);
  fs::remove(only_folder / "points" / "p00001-r0-v0" / "result.json");
  fs::create_directory(only_folder / "points" / "p00001-r0-v0" / "result.json");
  const test_support::Outcome merged_folder =
      test_support::runCommand(kAimloop + " merge " + only_folder.string());
  EXPECT_EQ(merged_folder.status, 2) << merged_folder.output;
  EXPECT_THAT(merged_folder.output,
              HasSubstr((only_folder / "points" / "p00001-r0-v0" / "result.json").string() +
                        ": is a directory"));
  fs::copy(clean, not_json, fs::copy_options::recursive);
  std::ofstream(not_json / "points" / "p00000-r0-v0" / "result.json", std::ios::binary)
      << "{\"seed\": ";
  const test_support::Outcome merged_text =
      test_support::runCommand(kAimloop + " merge " + not_json.string());
  EXPECT_EQ(merged_text.status, 2) << merged_text.output;
  EXPECT_THAT(
      merged_text.output,
      HasSubstr((not_json / "points" / "p00000-r0-v0" / "result.json").string() + ": not JSON"));

  // Resuming (with progress lines) redoes both, says which and why, and ends like the clean sweep.
  const test_support::Outcome resumed = test_support::runCommand(sweepCommand(dir, ""));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("redoing p00000-r0-v0: " + edited.string() +
                                        ": metrics.hits: 999 is more"));
  EXPECT_THAT(resumed.output,
              HasSubstr("redoing p00001-r0-v0: " + folder.string() + ": is a directory"));
  const std::regex percent(R"(([0-9.]+)%)"), runs(R"((\d+)/(\d+) runs done)");
  int progress_lines = 0;
  std::istringstream lines(resumed.output);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, runs)) {
      ++progress_lines;
      EXPECT_LE(std::stoi(m[1]), std::stoi(m[2])) << line;
      EXPECT_EQ(m[2], "2") << line;
    }
    for (auto it = std::sregex_iterator(line.begin(), line.end(), percent);
         it != std::sregex_iterator(); ++it)
      EXPECT_LE(std::stod((*it)[1]), 100.0) << line;
  }
  EXPECT_EQ(progress_lines, 3) << resumed.output;  // the start (0/2: nothing trusted) and one a run
  EXPECT_THAT(resumed.output, HasSubstr("0/2 runs done, no shots yet"));

  const std::string summary = readFile(dir / "summary.json");
  EXPECT_EQ(summary, clean_summary);
  expectRatesInUnitInterval(nlohmann::json::parse(summary));
  EXPECT_EQ(readFile(dir / "results.csv"), readFile(clean / "results.csv"));
  EXPECT_FALSE(fs::exists(folder / "inside")) << "the redone run's folder was not cleared";
  const sim::SweepPlan plan = sim::readSweepPlan({dir.string()});
  for (const sim::SweepJob& job : plan.jobs) {
    const sim::ResultFileCheck check =
        sim::checkResultFile(sim::jobResultPath(dir.string(), job), plan, job);
    EXPECT_EQ(check.state, valid) << job.id << ": " << check.problem;
  }
  const test_support::Outcome merged_again =
      test_support::runCommand(kAimloop + " merge " + dir.string());
  EXPECT_EQ(merged_again.status, 0) << merged_again.output;
  fs::remove_all(root);
}

}  // namespace
