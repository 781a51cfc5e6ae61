#include "sim/dataset/dataset_command.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "sim/dataset/dataset_recorder.hpp"
#include "sim/run/scenario_loader.hpp"
#include "tracker/app/cli_numbers.hpp"
#include "tracker/core/strict_yaml.hpp"

namespace sim {

CLI::App* addDatasetSubcommand(CLI::App& app, DatasetCommandArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "dataset", "Write frames, SJTU four-point labels and classifier crops from scenarios");
  cmd->add_option("scenarios", args.scenarios, "Scenario YAML files (run open loop)")->required();
  cmd->add_option("--out", args.out, "Dataset folder")->required();
  cmd->add_option("--every", args.every, "Keep every N-th delivered frame")
      ->transform(tracker::cli::integer(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", args.seed, "Seed of every scenario (default: each file's own)")
      ->transform(tracker::cli::integer(0, 1000000000));
  cmd->add_option("--set", args.sets, "Override a key in every scenario (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_flag("--no-images", args.no_images, "Labels and crops only, no frame PNGs");
  cmd->add_option("--egl-device", args.egl_device, "EGL device index (-1: first that works)")
      ->transform(tracker::cli::integer(-1, 255))
      ->capture_default_str();
  cmd->add_flag("--quiet", args.quiet, "No per-scenario line");
  return cmd;
}

int datasetCommand(const DatasetCommandArgs& args) {
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec || !std::filesystem::is_directory(args.out, ec))
    throw tracker::ConfigError("--out", "",
                               "cannot create the dataset folder \"" + args.out + "\"");
  std::vector<std::string> overrides = args.sets;
  if (args.seed >= 0) overrides.push_back("seed=" + std::to_string(args.seed));
  // Every file is checked before the first (slow) run starts.
  std::vector<Scenario> scenarios;
  for (const std::string& path : args.scenarios) scenarios.push_back(loadScenario(path, overrides));

  DatasetOptions options;
  options.out_dir = args.out;
  options.every = args.every;
  options.write_images = !args.no_images;
  options.egl_device = args.egl_device;
  DatasetRecorder recorder(options);
  for (const Scenario& sc : scenarios) {
    const int before = recorder.framesWritten();
    recorder.addScenario(sc);
    if (!args.quiet)
      std::fprintf(stderr, "%s: %d frames\n", sc.file.c_str(), recorder.framesWritten() - before);
  }
  const std::vector<int> counts = recorder.finish();
  if (!args.quiet) {
    std::fprintf(stderr, "%s: %d frames; crops per class:", args.out.c_str(),
                 recorder.framesWritten());
    for (int c = 0; c < static_cast<int>(counts.size()); ++c)
      std::fprintf(stderr, " %s %d", tracker::numberClassName(c), counts[c]);
    std::fprintf(stderr, "\n");
  }
  return 0;
}

}  // namespace sim
