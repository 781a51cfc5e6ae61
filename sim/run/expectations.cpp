#include "sim/run/expectations.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "tracker/core/strict_yaml.hpp"

namespace sim {

namespace {

bool holds(double actual, const std::string& op, double value) {
  if (op == ">=") return actual >= value;
  if (op == "<=") return actual <= value;
  if (op == ">") return actual > value;
  if (op == "<") return actual < value;
  if (op == "==") return actual == value;
  return false;
}

}  // namespace

void validateExpectationNames(const Scenario& scenario,
                              const std::vector<std::string>& known_metrics) {
  for (const Expectation& e : scenario.expect) {
    if (std::find(known_metrics.begin(), known_metrics.end(), e.metric) != known_metrics.end())
      continue;
    throw tracker::ConfigError(
        scenario.file, "expect." + e.metric,
        fmt::format("a metric name (one of: {})", fmt::join(known_metrics, ", ")));
  }
}

std::vector<ExpectationResult> checkExpectations(const std::vector<Expectation>& expectations,
                                                 const nlohmann::json& metrics) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : expectations) {
    ExpectationResult r{e, std::nullopt, false};
    auto it = metrics.find(e.metric);
    if (it != metrics.end() && it->is_number()) {
      r.actual = it->get<double>();
      r.passed = holds(*r.actual, e.op, e.value);
    }
    results.push_back(r);
  }
  return results;
}

nlohmann::json toJson(const std::vector<ExpectationResult>& results) {
  nlohmann::json out = nlohmann::json::array();
  for (const ExpectationResult& r : results) {
    out.push_back({{"metric", r.expectation.metric},
                   {"expected", fmt::format("{} {}", r.expectation.op, r.expectation.value)},
                   {"actual", r.actual ? nlohmann::json(*r.actual) : nlohmann::json(nullptr)},
                   {"passed", r.passed}});
  }
  return out;
}

}  // namespace sim
