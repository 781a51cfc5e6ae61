// `aimloop dataset SCENARIO... --out DIR [--every N] [--seed S] [--set k=v]... [--no-images]`:
// classifier training data and labelled frames from scenarios (docs/classifier.md).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace sim {

struct DatasetCommandArgs {
  std::vector<std::string> scenarios;
  std::string out;
  int every = 5;
  long long seed = -1;  // -1: each scenario's own
  std::vector<std::string> sets;
  bool no_images = false;
  bool quiet = false;
  int egl_device = -1;
};

// Adds the `dataset` subcommand to `app`, filling `args`.
CLI::App* addDatasetSubcommand(CLI::App& app, DatasetCommandArgs& args);

// Returns the exit status (0); throws tracker::ConfigError on bad input.
int datasetCommand(const DatasetCommandArgs& args);

}  // namespace sim
