// Every numeric option of armor_tracker and aimloop, given a value that is not a finite
// number in its range (nan, inf, overflow, trailing garbage, out of range, ...): the real
// binary exits with status 2 before opening any device, naming the option and the range.
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include "../support/run_command.hpp"

namespace {

using test_support::Outcome;
using test_support::runCommand;

const std::string kBin = AIMLOOP_BIN_DIR;
const std::string kScenario =
    std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/regression/chassis_spin.yaml";
// Never created: every command below must stop at its options.
const std::string kNoOut = "/nonexistent/aimloop_numeric_options_out";

struct NumericOption {
  std::string command;  // the binary and the arguments it needs, before the option
  std::string name;     // e.g. --sync-period-ms
  std::string range;    // as the message prints it, e.g. (0, 60000]
  bool integer;
  std::vector<std::string> out_of_range;  // values just past each end
};

std::vector<NumericOption> options() {
  const std::string tracker = kBin + "/armor_tracker --camera v4l2:/dev/nonexistent_video99";
  const std::string run = kBin + "/aimloop run " + kScenario + " --out " + kNoOut;
  const std::string sweep = kBin + "/aimloop sweep " + kScenario + " --quiet --out " + kNoOut;
  return {
      {tracker, "--baud", "[9600, 4000000]", true, {"9599", "4000001"}},
      {tracker, "--exposure-ms", "(0, 1000]", false, {"0", "1000.5"}},
      {tracker, "--gain", "[0, 10000]", false, {"-0.1", "10000.1"}},
      {tracker, "--width", "[1, 16384]", true, {"0", "16385"}},
      {tracker, "--height", "[1, 16384]", true, {"-480", "16385"}},
      {tracker, "--fps", "(0, 10000]", false, {"0", "10001"}},
      {tracker, "--stamp-delay-ms", "[-1000, 1000]", false, {"-1000.5", "1001"}},
      {tracker, "--sync-period-ms", "(0, 60000]", false, {"0", "60001"}},
      {tracker, "--imu-latency-ms", "[0, 1000]", false, {"-0.001", "1001"}},
      {run, "--egl-device", "[-1, 255]", true, {"-2", "256"}},
      {sweep, "--egl-device", "[-1, 255]", true, {"-2", "256"}},
      {sweep, "--jobs", "[0, 1024]", true, {"-1", "1025"}},
      {sweep, "--repeats", "[1, 1000000]", true, {"0", "1000001"}},
      {sweep, "--samples", "[0, 1000000]", true, {"-1", "1000001"}},
  };
}

// Every option gets nan and inf (the reported holes) and the values past both ends of its
// range; the other malformed texts go round the options, one each, since
// every process start costs about 0.3 s of CPU (OpenCV, MuJoCo). checked_number_test tries
// all of them on the parser itself.
std::vector<std::vector<std::string>> badValues(const std::vector<NumericOption>& all) {
  const std::vector<std::string> malformed = {"5abc",  "-inf", "NaN",  "1e400", "-1e400",
                                              "'1 2'", "' 5'", "'5 '", "0x10",  "++5",
                                              "abc",   "''",   "1e",   "+-5"};
  const std::vector<std::string> malformed_int = {"1.5", "1e3", "99999999999999999999"};
  std::vector<std::vector<std::string>> values;
  std::size_t next = 0, next_int = 0;
  for (const NumericOption& o : all) {
    std::vector<std::string> v = {"nan", "inf"};
    v.insert(v.end(), o.out_of_range.begin(), o.out_of_range.end());
    v.push_back(malformed[next++ % malformed.size()]);
    if (o.integer) v.push_back(malformed_int[next_int++ % malformed_int.size()]);
    values.push_back(v);
  }
  EXPECT_GE(next, malformed.size()) << "every malformed text is tried on some option";
  EXPECT_GE(next_int, malformed_int.size());
  return values;
}

// Runs the commands, a few at a time (each mostly waits on the dynamic loader).
std::vector<Outcome> runAll(const std::vector<std::string>& commands) {
  std::vector<Outcome> outcomes(commands.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w)
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < commands.size();) outcomes[i] = runCommand(commands[i]);
    });
  for (std::thread& t : workers) t.join();
  return outcomes;
}

TEST(NumericOptions, BadValuesExitWith2NamingTheOptionAndItsRange) {
  const std::vector<NumericOption> all = options();
  const std::vector<std::vector<std::string>> values = badValues(all);
  std::vector<std::string> commands, labels;
  std::vector<const NumericOption*> option_of;
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (const std::string& value : values[i]) {
      // "--opt=value" so a value starting with '-' is not read as another option.
      commands.push_back(all[i].command + " " + all[i].name + "=" + value);
      labels.push_back(all[i].command.substr(kBin.size() + 1, 12) + " " + all[i].name + "=" +
                       value);
      option_of.push_back(&all[i]);
    }
  }
  const std::vector<Outcome> outcomes = runAll(commands);
  for (std::size_t k = 0; k < commands.size(); ++k) {
    const Outcome& out = outcomes[k];
    const NumericOption& o = *option_of[k];
    EXPECT_EQ(out.status, 2) << labels[k] << "\n" << out.output;
    // "--gain: expected a number in [0, 10000], got ..." (an empty value: "... missing").
    EXPECT_EQ(out.output.rfind(o.name + ": ", 0), 0u) << labels[k] << "\n" << out.output;
    EXPECT_NE(out.output.find(o.range), std::string::npos) << labels[k] << "\n" << out.output;
  }
}

TEST(NumericOptions, ValuesInRangePassTheOptionCheck) {
  // The tracker then fails on the camera (status 2 too), not on the option.
  const std::string tracker = kBin + "/armor_tracker --camera v4l2:/dev/nonexistent_video99";
  const std::vector<std::string> args = {
      "--sync-period-ms 60000 --imu-latency-ms 0 --stamp-delay-ms -1000 --width 010",
      "--sync-period-ms=+5.5 --imu-latency-ms=1000 --baud 9600 --width 1 --height 16384 --fps 1e-3 "
      "--exposure-ms 1000 --gain 0"};
  std::vector<std::string> commands;
  for (const std::string& a : args) commands.push_back(tracker + " " + a);
  const std::vector<Outcome> outcomes = runAll(commands);
  for (std::size_t k = 0; k < args.size(); ++k) {
    EXPECT_EQ(outcomes[k].status, 2) << args[k] << "\n" << outcomes[k].output;
    EXPECT_NE(outcomes[k].output.find("nonexistent_video99"), std::string::npos)
        << args[k] << "\n"
        << outcomes[k].output;
    EXPECT_EQ(outcomes[k].output.find(": expected"), std::string::npos) << args[k] << "\n"
                                                                        << outcomes[k].output;
  }
}

TEST(NumericOptions, SweepShardRejectsNonIntegers) {
  const std::string sweep = kBin + "/aimloop sweep " + kScenario + " --quiet --out " + kNoOut;
  const std::vector<std::string> shards = {"nan/2",   "0/inf", "0/2abc",
                                           "1e400/2", "0x1/2", "1.0/2",
                                           "-1/2",    "2/2",   "0/99999999999999999999"};
  std::vector<std::string> commands;
  for (const std::string& shard : shards) commands.push_back(sweep + " --shard=" + shard);
  const std::vector<Outcome> outcomes = runAll(commands);
  for (std::size_t k = 0; k < shards.size(); ++k) {
    EXPECT_EQ(outcomes[k].status, 2) << shards[k] << "\n" << outcomes[k].output;
    EXPECT_NE(outcomes[k].output.find("--shard: expected K/N with integers 0 <= K < N"),
              std::string::npos)
        << shards[k] << "\n"
        << outcomes[k].output;
  }
}

}  // namespace
