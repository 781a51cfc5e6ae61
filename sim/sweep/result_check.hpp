// What a sweep trusts of a run's result.json. Resuming skips a run only when its result
// validates: the schema `aimloop run` writes (scenario, seed, passed, tracker, estimator,
// metrics with every metric name, the shots list), counts that agree with each other
// (0 <= hits <= shots, hit_rate == hits / shots, one shots entry a shot, rates in [0, 1]) and
// the job's identity as the plan records it (seed, tracker link, overridden estimator). Any
// other file there (edited, truncated, a folder, unreadable) is a run to redo, and for
// `aimloop merge` an error naming the file.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sim/sweep/spec.hpp"

namespace sim {

struct ResultFileCheck {
  enum class State { kMissing, kValid, kInvalid };
  State state = State::kMissing;
  nlohmann::json result;  // kValid: the parsed result.json
  std::string problem;    // kInvalid: why, naming the key or what keeps the file from being read
};

// The first problem of `result` as the result of `job` in `plan`, "" when there is none.
// Each problem names the key, e.g. "metrics.hits: 999 is more than metrics.shots (6)".
std::string resultProblem(const nlohmann::json& result, const SweepPlan& plan, const SweepJob& job);

// Reads and checks the result.json at `path`: kMissing when nothing is there at all.
ResultFileCheck checkResultFile(const std::string& path, const SweepPlan& plan,
                                const SweepJob& job);

}  // namespace sim
