// Checks a scenario's `expect:` entries against a run's metrics.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/world/scenario.hpp"

namespace sim {

struct ExpectationResult {
  Expectation expectation;
  std::optional<double> actual;  // empty when the metric is null (e.g. no kill happened)
  bool passed = false;
};

// Throws tracker::ConfigError naming `file` and `expect.<metric>` when a metric is not
// one of `known_metrics`. Run before the simulation so bad input fails fast.
void validateExpectationNames(const Scenario& scenario,
                              const std::vector<std::string>& known_metrics);

std::vector<ExpectationResult> checkExpectations(const std::vector<Expectation>& expectations,
                                                 const nlohmann::json& metrics);

nlohmann::json toJson(const std::vector<ExpectationResult>& results);

}  // namespace sim
