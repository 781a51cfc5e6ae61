#include "sim/sweep/result_check.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "sim/run/runner.hpp"

namespace fs = std::filesystem;

namespace sim {
namespace {

constexpr double kRateTolerance = 1e-9;

// Metrics that count something: integers >= 0, never null.
bool isCount(const std::string& name) {
  return name == "frames" || name == "shots" || name == "hits" || name == "hits_rejected" ||
         name == "shots_refused_heat";
}

// Metrics that are fractions: null (nothing to divide by) or in [0, 1].
bool isRate(const std::string& name) {
  return name == "hit_rate" || name == "detect_recall" || name == "detect_precision" ||
         name == "track_share_second_enemy";
}

std::string shown(const nlohmann::json& value) {
  const std::string text = value.dump();
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

// The estimator the job's overrides select (the last one wins), "" when none does.
std::string overriddenEstimator(const SweepPlan& plan, const SweepJob& job) {
  std::string estimator;
  for (const std::string& set : jobOverrides(plan, job)) {
    const std::size_t eq = set.find('=');
    if (eq == std::string::npos) continue;
    std::string key = set.substr(0, eq);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    if (key != "tracker.estimator") continue;
    try {
      const YAML::Node value = YAML::Load(set.substr(eq + 1));
      if (value.IsScalar()) estimator = value.as<std::string>();
    } catch (const YAML::Exception&) {
      // The plan's values were checked when it was made; an unreadable one checks nothing.
    }
  }
  return estimator;
}

std::string metricProblem(const std::string& name, const nlohmann::json& value) {
  const std::string key = "metrics." + name;
  if (isCount(name)) {
    if (!value.is_number_integer())
      return key + ": expected a count (an integer), got " + shown(value);
    if (value.is_number_unsigned()) return "";
    if (value.get<int64_t>() < 0) return key + ": a count cannot be negative, got " + shown(value);
    return "";
  }
  if (value.is_null()) return name == "sim_seconds" ? key + ": expected a number, got null" : "";
  if (!value.is_number()) return key + ": expected a number or null, got " + shown(value);
  const double v = value.get<double>();
  if (!std::isfinite(v) || v < 0.0) return key + ": expected a number >= 0, got " + shown(value);
  // hit_rate is checked against hits / shots instead, which also keeps it in [0, 1].
  if (isRate(name) && name != "hit_rate" && v > 1.0)
    return key + ": a rate must lie in [0, 1], got " + shown(value);
  return "";
}

}  // namespace

std::string resultProblem(const nlohmann::json& result, const SweepPlan& plan,
                          const SweepJob& job) {
  if (!result.is_object()) return "expected a JSON object, got " + shown(result);
  const auto require = [&](const char* key, bool (nlohmann::json::*is)() const noexcept,
                           const char* what) -> std::string {
    const auto it = result.find(key);
    if (it == result.end()) return std::string(key) + ": missing";
    if (!((*it).*is)()) return fmt::format("{}: expected {}, got {}", key, what, shown(*it));
    return "";
  };
  for (const std::string& problem :
       {require("scenario", &nlohmann::json::is_string, "a string"),
        require("seed", &nlohmann::json::is_number_integer, "an unsigned integer"),
        require("passed", &nlohmann::json::is_boolean, "true or false"),
        require("tracker", &nlohmann::json::is_string, "a string"),
        require("estimator", &nlohmann::json::is_string, "a string"),
        require("metrics", &nlohmann::json::is_object, "an object"),
        require("shots", &nlohmann::json::is_array, "a list")})
    if (!problem.empty()) return problem;

  // The job it claims to be: the plan's seed, link and (where overridden) estimator.
  if (!result["seed"].is_number_unsigned() && result["seed"].get<int64_t>() < 0)
    return "seed: expected an unsigned integer, got " + shown(result["seed"]);
  const uint64_t seed = result["seed"].get<uint64_t>();
  if (seed != job.seed)
    return fmt::format("seed: {} is not the seed of job {} ({})", seed, job.id, job.seed);
  const SweepVariant& variant = plan.definition.variants.at(static_cast<std::size_t>(job.variant));
  if (result["tracker"] != variant.tracker)
    return "tracker: " + shown(result["tracker"]) + " is not the link of variant " + variant.name +
           " (\"" + variant.tracker + "\")";
  const std::string estimator = variant.tracker == "inproc" ? overriddenEstimator(plan, job) : "";
  if (!estimator.empty() && result["estimator"] != estimator)
    return "estimator: " + shown(result["estimator"]) + " is not the job's tracker.estimator (\"" +
           estimator + "\")";

  const nlohmann::json& metrics = result["metrics"];
  for (const std::string& name : metricNames()) {
    const auto it = metrics.find(name);
    if (it == metrics.end()) return "metrics." + name + ": missing";
    const std::string problem = metricProblem(name, *it);
    if (!problem.empty()) return problem;
  }

  const int64_t shots = metrics["shots"].get<int64_t>(), hits = metrics["hits"].get<int64_t>();
  if (hits > shots)
    return fmt::format("metrics.hits: {} is more than metrics.shots ({})", hits, shots);
  const nlohmann::json& hit_rate = metrics["hit_rate"];
  if (shots == 0 && !hit_rate.is_null())
    return "metrics.hit_rate: expected null with no shots, got " + shown(hit_rate);
  if (shots > 0) {
    const double expected = static_cast<double>(hits) / static_cast<double>(shots);
    if (hit_rate.is_null() || std::abs(hit_rate.get<double>() - expected) > kRateTolerance)
      return fmt::format("metrics.hit_rate: {} is not metrics.hits / metrics.shots ({} / {} = {})",
                         shown(hit_rate), hits, shots, expected);
  }

  const nlohmann::json& log = result["shots"];
  if (static_cast<int64_t>(log.size()) != shots)
    return fmt::format("shots: {} entries, but metrics.shots is {}", log.size(), shots);
  int64_t logged_hits = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const auto hit = log[i].is_object() ? log[i].find("hit") : log[i].end();
    if (!log[i].is_object() || hit == log[i].end() || !hit->is_boolean())
      return fmt::format("shots[{}]: expected an object with \"hit\": true or false, got {}", i,
                         shown(log[i]));
    if (hit->get<bool>()) ++logged_hits;
  }
  if (logged_hits != hits)
    return fmt::format("shots: {} entries are hits, but metrics.hits is {}", logged_hits, hits);
  return "";
}

ResultFileCheck checkResultFile(const std::string& path, const SweepPlan& plan,
                                const SweepJob& job) {
  ResultFileCheck check;
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (status.type() == fs::file_type::not_found) return check;
  check.state = ResultFileCheck::State::kInvalid;
  if (ec) {
    check.problem = "cannot be read: " + ec.message();
    return check;
  }
  if (fs::is_directory(fs::status(path, ec))) {
    check.problem = "is a directory, not a file";
    return check;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    check.problem = std::string("cannot be read: ") + std::strerror(errno);
    return check;
  }
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    check.problem = std::string("cannot be read: ") + std::strerror(errno);
    return check;
  }
  nlohmann::json result;
  try {
    result = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    check.problem = std::string("not JSON: ") + e.what();
    return check;
  }
  check.problem = resultProblem(result, plan, job);
  if (!check.problem.empty()) return check;
  check.state = ResultFileCheck::State::kValid;
  check.result = std::move(result);
  return check;
}

}  // namespace sim
