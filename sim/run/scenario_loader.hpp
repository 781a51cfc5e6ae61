// Loading scenarios from YAML (format: docs/scenario-format.md).
// All errors are tracker::ConfigError naming the file (or the --set override), the key
// path and what was expected.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sim/world/scenario.hpp"
#include "tracker/core/strict_yaml.hpp"

namespace sim {

// Loads `path`, resolving `extends:` chains (paths relative to the extending file; deep
// merge of mappings, the extending file wins), applies `overrides` ("key.path=value", the
// value parsed as YAML) in order, then reads the result strictly and checks the rules
// across keys. Each file of a chain is checked on its own first, so an error names the
// file it is in.
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

// Reads an already merged tree (no `extends` resolution) strictly, with the cross-key
// rules; `file` is used in messages and stored in Scenario::file.
Scenario scenarioFromYaml(const YAML::Node& root, const std::string& file);

// Deep merge of two trees (tracker/core/strict_yaml.hpp: the tracker setup merges too).
using tracker::mergeYaml;

// Applies one "key.path=value" override to `root` (a mapping). Throws ConfigError naming
// `label` when the text is malformed or the path runs through a non-mapping value.
void applyOverride(YAML::Node& root, const std::string& override_text, const std::string& label);

// Parses an expectation such as ">= 0.8" (operators >=, <=, >, <, ==).
Expectation parseExpectation(const tracker::StrictValue& value, const std::string& metric);

}  // namespace sim
