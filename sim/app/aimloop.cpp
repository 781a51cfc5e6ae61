// aimloop: the harness CLI. Exit status: 0 all expectations hold, 1 one failed,
// 2 bad input (scenario, config or command line), 3 the run itself failed; a `run --tracker
// exe:` ended by SIGINT or SIGTERM exits 128 + the signal (130, 143) once its tracker is gone.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "sim/budget/budget_command.hpp"
#include "sim/dataset/dataset_command.hpp"
#include "sim/links/tracker_setup.hpp"
#include "sim/process/child_process.hpp"
#include "sim/realism/command.hpp"
#include "sim/render/egl_context.hpp"
#include "sim/run/result_file.hpp"
#include "sim/run/runner.hpp"
#include "sim/run/scenario_loader.hpp"
#include "sim/sweep/command.hpp"
#include "tracker/app/cli_numbers.hpp"
#include "tracker/core/strict_yaml.hpp"

#include <unistd.h>

namespace {

constexpr int kExitFailedExpectation = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitRunFailed = 3;

struct RunArgs {
  std::string scenario;
  std::string tracker = "inproc";
  std::string tracker_config;
  std::string out = "out/run";
  std::vector<std::string> sets;
  bool video = false;
  bool video_on_fail = false;
  std::string video_window;
  bool quiet = false;
  int egl_device = -1;
};

constexpr const char* kExePrefix = "exe:";

sim::TrackerKind parseTrackerKind(const std::string& name) {
  if (name.rfind(kExePrefix, 0) == 0) return sim::TrackerKind::Executable;
  return sim::builtInTrackerKind(name).value_or(sim::TrackerKind::InProcess);
}

// --tracker: none, inproc, oracle, oracle_causal or exe:PATH with PATH an executable file.
std::string checkTrackerOption(const std::string& value) {
  if (sim::builtInTrackerKind(value)) return "";
  if (value.rfind(kExePrefix, 0) != 0)
    return "expected " + sim::builtInTrackerNames() + " or exe:PATH, got \"" + value + "\"";
  const std::string path = value.substr(std::string(kExePrefix).size());
  std::error_code ec;  // a directory passes access(X_OK) and then fails to start
  if (!std::filesystem::is_regular_file(path, ec) || ::access(path.c_str(), X_OK) != 0)
    return "exe:" + path + ": not an executable file";
  return "";
}

// A device index that cannot exist is bad input; a device that exists but fails is not.
void checkEglDeviceIndex(int index) {
  if (index == -1) return;
  if (index < -1)
    throw tracker::ConfigError("--egl-device", "",
                               "expected -1 or a device index >= 0, got " + std::to_string(index));
  const auto devices = sim::listEglDevices();
  if (index >= static_cast<int>(devices.size()))
    throw tracker::ConfigError("--egl-device", "",
                               "expected -1 or a device index below " +
                                   std::to_string(devices.size()) + ", got " +
                                   std::to_string(index) + " (see `aimloop devices`)");
}

// --video-window T0:T1 (simulated seconds).
void parseVideoWindow(const std::string& text, sim::RunOptions& options) {
  if (text.empty()) return;
  const auto colon = text.find(':');
  char* end0 = nullptr;
  char* end1 = nullptr;
  const std::string a = text.substr(0, colon),
                    b = colon == std::string::npos ? "" : text.substr(colon + 1);
  const double t0 = std::strtod(a.c_str(), &end0), t1 = std::strtod(b.c_str(), &end1);
  if (colon == std::string::npos || a.empty() || b.empty() || *end0 || *end1 || !(t0 >= 0) ||
      !(t1 > t0))
    throw tracker::ConfigError("--video-window", "",
                               "expected T0:T1 with 0 <= T0 < T1 (seconds), got \"" + text + "\"");
  options.video_from = t0;
  options.video_to = t1;
}

// A folder that cannot be created is bad input (a path under /proc, through a file, ...).
void createOutputFolder(const std::string& out) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out, ec))
    throw tracker::ConfigError(
        "--out", "",
        "cannot create the output folder \"" + out + "\"" + (ec ? ": " + ec.message() : ""));
}

int runCommand(const RunArgs& args) {
  checkEglDeviceIndex(args.egl_device);
  const sim::Scenario scenario = sim::loadScenario(args.scenario, args.sets);
  sim::validateExpectationNames(scenario, sim::metricNames());
  sim::RunOptions options;
  options.tracker = parseTrackerKind(args.tracker);
  options.tracker_setup = sim::trackerSetupFor(scenario, args.tracker_config);
  if (options.tracker == sim::TrackerKind::Executable) {
    options.tracker_executable = args.tracker.substr(std::string(kExePrefix).size());
    // The tracker runs in a process group of its own, out of reach of a terminal's Ctrl-C: the
    // link sees the signal, gives up, and ends the tracker and removes its socket on the way out.
    sim::installStopSignalHandler();
  }
  options.out_dir = args.out;
  options.video = args.video;
  options.video_on_fail = args.video_on_fail;
  parseVideoWindow(args.video_window, options);
  options.egl_device = args.egl_device;
  options.progress = !args.quiet && ::isatty(STDERR_FILENO);

  createOutputFolder(args.out);
  const sim::RunResult result = sim::runScenario(scenario, options);
  if (sim::stopSignal() != 0) return 128 + sim::stopSignal();
  const std::string result_path = (std::filesystem::path(args.out) / "result.json").string();
  sim::writeJsonAtomically(result_path, sim::resultJson(scenario, options, result));
  if (!args.quiet) {
    std::fprintf(stderr, "%s: %s (%s)\n", scenario.name.c_str(),
                 result.passed ? "passed" : "FAILED", result_path.c_str());
    for (const sim::ExpectationResult& e : result.expectations) {
      if (e.passed) continue;
      std::fprintf(stderr, "  expectation failed: %s %s %g, actual %s\n",
                   e.expectation.metric.c_str(), e.expectation.op.c_str(), e.expectation.value,
                   e.actual ? std::to_string(*e.actual).c_str() : "null");
    }
  }
  return result.passed ? 0 : kExitFailedExpectation;
}

int devicesCommand() {
  std::cout << sim::describeEglDevices(sim::listEglDevices());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The in-process tracker logs through spdlog as the robot binary does; in the harness only
  // its warnings matter, and they go to stderr.
  spdlog::set_default_logger(spdlog::stderr_color_mt("tracker"));
  spdlog::set_level(spdlog::level::warn);
  CLI::App app{"aimloop: simulation-in-the-loop harness for the RoboMaster armor tracker"};
  app.require_subcommand(1);

  RunArgs args;
  CLI::App* run = app.add_subcommand("run", "Run one scenario and write OUT/result.json");
  run->add_option("scenario", args.scenario, "Scenario YAML file")->required();
  run->add_option("--tracker", args.tracker,
                  "Tracker link: none (open loop), inproc, oracle, oracle_causal (the present "
                  "only), exe:PATH (the tracker binary, lockstep)")
      ->check(CLI::Validator(checkTrackerOption, "TRACKER"))
      ->capture_default_str();
  run->add_option("--tracker-config", args.tracker_config,
                  "Tracker config YAML (default: tracker/config/default.yaml)");
  run->add_option("--out", args.out, "Output folder")->capture_default_str();
  run->add_option("--set", args.sets,
                  "Override a scenario key: --set enemy.spin.rate=7 (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_flag("--video", args.video, "Also write OUT/video.mp4 with overlays");
  run->add_flag("--video-on-fail", args.video_on_fail,
                "Write OUT/video.mp4 but keep it only when an expectation fails (CI artifacts)");
  run->add_option("--video-window", args.video_window,
                  "Only this span of simulated time in the video, T0:T1 s");
  run->add_option("--egl-device", args.egl_device, "EGL device index (-1: first that works)")
      ->transform(tracker::cli::integer(-1, 255))
      ->capture_default_str();
  run->add_flag("--quiet", args.quiet, "No progress line and no summary");

  app.add_subcommand("devices", "List the EGL devices rendering can use");

  // Sweeps: docs/sweeps.md.
  sim::SweepCommandArgs sweep_args;
  CLI::App* sweep =
      app.add_subcommand("sweep", "Run a scenario over a grid of keys, variants and repeats");
  sweep->add_option("scenario", sweep_args.base, "Base scenario YAML")->required();
  sweep
      ->add_option("--grid,--param", sweep_args.grid,
                   "Swept key: key=v1,v2,... (YAML values) or key=lo:hi:step (repeatable; "
                   "cartesian product)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sweep
      ->add_option("--random", sweep_args.random,
                   "Key drawn uniformly per sample: key=lo:hi (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sweep
      ->add_option("--samples", sweep_args.samples, "Random samples per grid point (with --random)")
      ->transform(tracker::cli::integer(0, 1000000));
  sweep
      ->add_option("--repeats,--repeat", sweep_args.repeats,
                   "Runs per point, each with its own seed")
      ->transform(tracker::cli::integer(1, 1000000))
      ->capture_default_str();
  sweep
      ->add_option(
          "--compare", sweep_args.compare,
          "Variants run on the same points and seeds: key=v1,v2 (repeatable; cartesian product)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sweep
      ->add_option("--tracker", sweep_args.trackers,
                   "Tracker links, each a variant: none, inproc, oracle, oracle_causal")
      ->delimiter(',')
      ->capture_default_str();
  sweep->add_flag("--oracle", sweep_args.oracle,
                  "Add the oracle (ground-truth target) as a variant: the ceiling");
  sweep->add_option("--set", sweep_args.sets, "Override a scenario key in every run (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sweep->add_option("--tracker-config", sweep_args.tracker_config,
                    "Tracker config YAML for every run");
  sweep->add_option("--out", sweep_args.out, "Sweep folder (resumes the sweep already there)")
      ->required();
  sweep->add_option("--jobs,-j", sweep_args.jobs, "Runs in parallel (0: one per core)")
      ->transform(tracker::cli::integer(0, 1024))
      ->capture_default_str();
  sweep->add_option("--shard", sweep_args.shard, "Run only share K of N: K/N")
      ->capture_default_str();
  sweep->add_flag("--plot", sweep_args.plot,
                  "Also draw the plots (tools/plot_sweep) into OUT/plots");
  sweep->add_flag("--quiet", sweep_args.quiet, "No progress output");
  sweep
      ->add_option("--egl-device", sweep_args.egl_device,
                   "EGL device index for every run (-1: first that works)")
      ->transform(tracker::cli::integer(-1, 255))
      ->capture_default_str();
  sweep->add_flag("--video", sweep_args.video, "Each run also writes its video.mp4");

  sim::MergeCommandArgs merge_args;
  CLI::App* merge = app.add_subcommand(
      "merge",
      "Combine sweep or budget folders (shards) into results.csv, summary.json, budget.json");
  merge->add_option("dirs", merge_args.dirs, "Sweep folders of one sweep")->required();
  merge->add_option("--out", merge_args.out, "Output folder (default: the first folder)");
  merge->add_flag("--plot", merge_args.plot,
                  "Also draw the plots (tools/plot_sweep) into OUT/plots");

  // The error budget: docs/match.md.
  sim::BudgetCommandArgs budget_args;
  CLI::App* budget = sim::addBudgetSubcommand(app, budget_args);

  sim::DatasetCommandArgs dataset_args;
  CLI::App* dataset = sim::addDatasetSubcommand(app, dataset_args);

  // Sim versus real on labelled footage: docs/realism.md.
  sim::RealismCommandArgs realism_args;
  CLI::App* realism = app.add_subcommand(
      "realism", "Render labelled real plates in the simulator and compare crop statistics");
  realism->add_option("--real", realism_args.real, "Image folder of a data set (repeatable)")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  realism->add_option("--labels", realism_args.labels, "Its label folder (one per --real)")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  realism->add_option("--format", realism_args.formats, "sjtu4pt | pylabel (once, or per set)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  realism->add_option("--calib", realism_args.calibs, "Calibration YAML (once, or per set)")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  realism
      ->add_option("--exposure-ms", realism_args.exposure_ms,
                   "Exposure of the render, ms (once, or per set; default: the scenario's)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  realism
      ->add_option("--lighting", realism_args.lighting,
                   "arena.lighting of the render: flat, dim_hall, bright_hall (once, or per set)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  realism->add_option("--name", realism_args.names, "Set names in the report (one per --real)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  realism->add_option("--set", realism_args.sets, "Override a scenario key (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  realism->add_option("--scenario", realism_args.scenario, "Scenario for arena and camera model")
      ->capture_default_str();
  realism->add_option("--tracker-config", realism_args.tracker_config,
                      "Tracker config for the detector's brightness threshold");
  realism->add_option("--out", realism_args.out, "Output folder")->required();
  realism->add_option("--egl-device", realism_args.egl_device, "EGL device index (-1: first)")
      ->transform(tracker::cli::integer(-1, 255));
  realism->add_flag("--quiet", realism_args.quiet, "No table on stdout");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (run->parsed()) return runCommand(args);
    if (sweep->parsed()) return sim::sweepCommand(sweep_args, "/proc/self/exe");
    if (budget->parsed()) return sim::budgetCommand(budget_args, "/proc/self/exe");
    if (merge->parsed()) return sim::mergeSweepOrBudgetCommand(merge_args);
    if (dataset->parsed()) return sim::datasetCommand(dataset_args);
    if (realism->parsed()) return sim::realismCommand(realism_args);
    return devicesCommand();
  } catch (const tracker::ConfigError& e) {
    std::fprintf(stderr, "aimloop: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aimloop: error: %s\n", e.what());
    if (sim::stopSignal() != 0) return 128 + sim::stopSignal();
    return kExitRunFailed;
  }
}
