#include "sim/sweep/spec.hpp"

#include "sim/world/splitmix64.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <set>

#include <fmt/format.h>

#include "sim/links/tracker_link.hpp"
#include "sim/links/tracker_setup.hpp"
#include "sim/run/runner.hpp"
#include "sim/run/scenario_loader.hpp"
#include "tracker/core/checked_number.hpp"
#include "tracker/core/strict_yaml.hpp"

namespace sim {
namespace {

using tracker::ConfigError;

constexpr std::size_t kMaxValuesPerAxis = 100000;
constexpr std::size_t kMaxJobs = 1000000;

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

bool isKeyPath(const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.') return false;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const char c = key[i];
    if (c == '.' && key[i + 1] == '.') return false;
    if (c != '.' && c != '_' && !std::isalnum(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// Splits "key=rest" and checks the key path.
std::pair<std::string, std::string> splitKeyValue(const std::string& text,
                                                  const std::string& option) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw ConfigError(option, "", "expected key.path=values, got \"" + text + "\"");
  const std::string key = trim(text.substr(0, eq));
  if (!isKeyPath(key))
    throw ConfigError(option, "",
                      "malformed key path \"" + key +
                          "\": expected names of letters, digits and _ joined by dots");
  if (key == "seed")
    throw ConfigError(option, "",
                      "seed cannot be swept: each point's seed is derived from the base seed, "
                      "the point and the repeat (use --repeats, or --set seed=N for the base)");
  return {key, text.substr(eq + 1)};
}

// Splits at commas outside brackets, braces and quotes.
std::vector<std::string> splitTopLevel(const std::string& text, const std::string& option) {
  std::vector<std::string> items;
  std::string current;
  int depth = 0;
  char quote = 0;
  for (const char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      if (--depth < 0) throw ConfigError(option, "", "unbalanced brackets in \"" + text + "\"");
    } else if (c == ',' && depth == 0) {
      items.push_back(trim(current));
      current.clear();
      continue;
    }
    current += c;
  }
  if (quote || depth != 0)
    throw ConfigError(option, "", "unbalanced brackets or quotes in \"" + text + "\"");
  items.push_back(trim(current));
  return items;
}

bool parseNumber(const std::string& text, double& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(out);
}

// Digits after the decimal point ("0.25" -> 2), so range values print as written.
int decimalsOf(const std::string& number) {
  const std::string t = trim(number);
  const std::size_t dot = t.find('.');
  if (dot == std::string::npos || t.find_first_of("eE") != std::string::npos) return -1;
  return static_cast<int>(t.size() - dot - 1);
}

// "0.50" -> "0.5", "2.0" -> "2", "-0" -> "0".
std::string withoutTrailingZeros(std::string text) {
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text == "-0" ? "0" : text;
}

// "lo:hi:step" -> its values as text; false when `item` is not a range at all.
bool expandRange(const std::string& item, const std::string& option,
                 std::vector<std::string>& out) {
  const std::size_t c1 = item.find(':');
  if (c1 == std::string::npos) return false;
  const std::size_t c2 = item.find(':', c1 + 1);
  if (c2 == std::string::npos || item.find(':', c2 + 1) != std::string::npos) return false;
  const std::string parts[3] = {item.substr(0, c1), item.substr(c1 + 1, c2 - c1 - 1),
                                item.substr(c2 + 1)};
  double lo = 0, hi = 0, step = 0;
  if (!parseNumber(parts[0], lo) || !parseNumber(parts[1], hi) || !parseNumber(parts[2], step))
    return false;
  if (step == 0.0 || (hi - lo) * step < 0.0)
    throw ConfigError(
        option, "", "range \"" + item + "\": the step must be non-zero and go from lo towards hi");
  const double steps = (hi - lo) / step;
  const double count = std::floor(steps + 1e-9) + 1.0;
  if (count > static_cast<double>(kMaxValuesPerAxis))
    throw ConfigError(
        option, "",
        "range \"" + item + "\" has more than " + std::to_string(kMaxValuesPerAxis) + " values");
  // Print with as many decimals as the range was written with; exponent notation: shortest.
  int decimals = 0;
  for (const std::string& p : parts) {
    const int d = decimalsOf(p);
    if (d < 0 && trim(p).find_first_of("eE") != std::string::npos) {
      decimals = -1;
      break;
    }
    decimals = std::max(decimals, d);
  }
  for (int i = 0; i < static_cast<int>(count); ++i) {
    const double v = lo + i * step;  // not accumulated, so no drift
    out.push_back(decimals >= 0 ? withoutTrailingZeros(fmt::format("{:.{}f}", v, decimals))
                                : fmt::format("{}", v));
  }
  return true;
}

void checkDistinctKeys(const SweepDefinition& d) {
  std::set<std::string> seen;
  const auto add = [&](const std::string& key, const std::string& option) {
    if (!seen.insert(key).second)
      throw ConfigError(option, "", "key \"" + key + "\" is swept twice");
  };
  for (const SweepAxis& a : d.grid) add(a.key, "--grid");
  for (const SweepRandomAxis& a : d.random) add(a.key, "--random");
}

void checkDefinition(const SweepDefinition& d) {
  if (d.base.empty()) throw ConfigError("aimloop sweep", "", "no base scenario given");
  if (d.repeats < 1)
    throw ConfigError("--repeats", "",
                      "expected an integer >= 1, got " + std::to_string(d.repeats));
  if (!d.random.empty() && d.samples < 1)
    throw ConfigError("--samples", "", "--random needs --samples N with N >= 1");
  if (d.random.empty() && d.samples != 0)
    throw ConfigError("--samples", "", "--samples needs at least one --random key=lo:hi");
  if (d.variants.empty()) throw ConfigError("aimloop sweep", "", "no variant to run");
  checkDistinctKeys(d);
}

// Grid points (first key slowest) times random samples: the swept values of each point.
std::vector<std::vector<std::string>> expandPoints(const SweepDefinition& d, uint64_t base_seed) {
  std::vector<std::vector<std::string>> combos{{}};
  for (const SweepAxis& axis : d.grid) {
    std::vector<std::vector<std::string>> next;
    for (const auto& combo : combos)
      for (const std::string& v : axis.values) {
        next.push_back(combo);
        next.back().push_back(v);
      }
    combos = std::move(next);
    if (combos.size() > kMaxJobs)
      throw ConfigError("--grid", "", "more than " + std::to_string(kMaxJobs) + " points");
  }
  if (d.random.empty()) return combos;
  std::vector<std::vector<std::string>> points;
  for (const auto& combo : combos)
    for (int s = 0; s < d.samples; ++s) {
      const int index = static_cast<int>(points.size());
      // Each point draws from its own stream, so its values do not depend on the others.
      std::mt19937_64 rng(splitmix64(base_seed ^ 0x5EEDull) ^
                          splitmix64(static_cast<uint64_t>(index)));
      points.push_back(combo);
      for (const SweepRandomAxis& a : d.random) {
        std::uniform_real_distribution<double> uniform(a.lo, a.hi);
        points.back().push_back(fmt::format("{}", a.lo == a.hi ? a.lo : uniform(rng)));
      }
    }
  return points;
}

}  // namespace

std::vector<std::string> jobOverrides(const SweepPlan& plan, const SweepJob& job) {
  std::vector<std::string> sets = plan.definition.sets;
  for (std::size_t k = 0; k < plan.keys.size(); ++k)
    sets.push_back(plan.keys[k] + "=" + job.values[k]);
  const SweepVariant& variant = plan.definition.variants[static_cast<std::size_t>(job.variant)];
  sets.insert(sets.end(), variant.sets.begin(), variant.sets.end());
  sets.push_back("seed=" + std::to_string(job.seed));
  return sets;
}

namespace {

// Loads what each distinct (point, variant) would run, so bad values fail before any run.
void validateJobs(const SweepPlan& plan) {
  std::set<std::pair<int, int>> checked;
  for (const SweepJob& job : plan.jobs) {
    if (!checked.insert({job.point, job.variant}).second) continue;
    const Scenario scenario = loadScenario(plan.definition.base, jobOverrides(plan, job));
    validateExpectationNames(scenario, metricNames());
    if (plan.definition.variants[static_cast<std::size_t>(job.variant)].tracker == "inproc")
      trackerConfigFor(scenario, plan.definition.tracker_config);
  }
}

nlohmann::json toJson(const SweepAxis& a) { return {{"key", a.key}, {"values", a.values}}; }

}  // namespace

SweepAxis parseSweepAxis(const std::string& text, const std::string& option) {
  const auto [key, rest] = splitKeyValue(text, option);
  SweepAxis axis;
  axis.key = key;
  for (const std::string& item : splitTopLevel(rest, option)) {
    if (item.empty()) throw ConfigError(option, "", "empty value in \"" + text + "\"");
    if (expandRange(item, option, axis.values)) continue;
    tracker::parseYaml(item, option + " " + key);  // throws ConfigError with the YAML problem
    axis.values.push_back(item);
  }
  std::set<std::string> distinct(axis.values.begin(), axis.values.end());
  if (distinct.size() != axis.values.size())
    throw ConfigError(option, "", "key \"" + key + "\" lists a value twice");
  if (axis.values.size() > kMaxValuesPerAxis)
    throw ConfigError(
        option, "",
        "more than " + std::to_string(kMaxValuesPerAxis) + " values for \"" + key + "\"");
  return axis;
}

SweepRandomAxis parseRandomAxis(const std::string& text) {
  const auto [key, rest] = splitKeyValue(text, "--random");
  const std::size_t colon = rest.find(':');
  SweepRandomAxis axis;
  axis.key = key;
  if (colon == std::string::npos || !parseNumber(rest.substr(0, colon), axis.lo) ||
      !parseNumber(rest.substr(colon + 1), axis.hi) || axis.lo > axis.hi)
    throw ConfigError("--random", "",
                      "expected key.path=lo:hi with numbers lo <= hi, got \"" + text + "\"");
  return axis;
}

SweepShard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto bad = [&]() {
    return ConfigError("--shard", "",
                       "expected K/N with integers 0 <= K < N, got \"" + text + "\"");
  };
  if (slash == std::string::npos) throw bad();
  const std::string k = trim(text.substr(0, slash)), n = trim(text.substr(slash + 1));
  constexpr int64_t kMaxShards = 999999999;
  int64_t index = 0, count = 0;
  if (!tracker::parseCheckedInteger(k, 0, kMaxShards, index).empty() ||
      !tracker::parseCheckedInteger(n, 1, kMaxShards, count).empty() || index >= count)
    throw bad();
  return SweepShard{static_cast<int>(index), static_cast<int>(count)};
}

std::vector<SweepVariant> makeVariants(const std::vector<std::string>& tracker_links,
                                       const std::vector<SweepAxis>& compare) {
  if (tracker_links.empty()) throw ConfigError("--tracker", "", "no tracker link given");
  std::set<std::string> keys;
  for (const SweepAxis& axis : compare)
    if (!keys.insert(axis.key).second)
      throw ConfigError("--compare", "", "key \"" + axis.key + "\" compared twice");
  std::vector<SweepVariant> variants;
  std::set<std::string> links_seen;
  for (const std::string& link : tracker_links) {
    if (!builtInTrackerKind(link))
      throw ConfigError("--tracker", "",
                        "expected one of " + builtInTrackerNames() + ", got \"" + link + "\"");
    if (!links_seen.insert(link).second) continue;
    const bool runs_tracker = link == "inproc";
    std::vector<SweepVariant> combos{{"", link, {}}};
    for (const SweepAxis& axis : compare) {
      if (!runs_tracker && axis.key.rfind("tracker.", 0) == 0) continue;  // no tracker to configure
      std::vector<SweepVariant> next;
      for (const SweepVariant& v : combos)
        for (const std::string& value : axis.values) {
          SweepVariant n = v;
          n.name += (n.name.empty() ? "" : "/") + value;
          n.sets.push_back(axis.key + "=" + value);
          next.push_back(n);
        }
      combos = std::move(next);
    }
    for (SweepVariant& v : combos) {
      // An inproc variant is named by its compared values; the others by their link.
      if (!runs_tracker) v.name = v.name.empty() ? link : link + "/" + v.name;
      if (v.name.empty()) v.name = link;
      variants.push_back(v);
    }
  }
  return variants;
}

uint64_t derivePointSeed(uint64_t base_seed, int point, int repeat) {
  const uint64_t p = splitmix64(base_seed ^ splitmix64(static_cast<uint64_t>(point)));
  return splitmix64(p ^ splitmix64(0xA5A5A5A5ull + static_cast<uint64_t>(repeat)));
}

SweepPlan planSweep(const SweepDefinition& definition) {
  checkDefinition(definition);
  SweepPlan plan;
  plan.definition = definition;
  plan.base_seed = loadScenario(definition.base, definition.sets).seed;
  for (const SweepAxis& a : definition.grid) plan.keys.push_back(a.key);
  for (const SweepRandomAxis& a : definition.random) plan.keys.push_back(a.key);

  const std::vector<std::vector<std::string>> points = expandPoints(definition, plan.base_seed);
  plan.points = static_cast<int>(points.size());
  const std::size_t total =
      points.size() * static_cast<std::size_t>(definition.repeats) * definition.variants.size();
  if (total > kMaxJobs)
    throw ConfigError("aimloop sweep", "", "more than " + std::to_string(kMaxJobs) + " runs");
  for (int p = 0; p < plan.points; ++p)
    for (int r = 0; r < definition.repeats; ++r)
      for (int v = 0; v < static_cast<int>(definition.variants.size()); ++v) {
        SweepJob job;
        job.id = fmt::format("p{:05d}-r{}-v{}", p, r, v);
        job.point = p;
        job.repeat = r;
        job.variant = v;
        job.values = points[static_cast<std::size_t>(p)];
        job.seed = derivePointSeed(plan.base_seed, p, r);
        plan.jobs.push_back(std::move(job));
      }
  validateJobs(plan);
  return plan;
}

bool inShard(const SweepPlan& plan, const SweepJob& job, const SweepShard& shard) {
  const long unit = static_cast<long>(job.point) * plan.definition.repeats + job.repeat;
  return unit % shard.count == shard.index;
}

std::vector<std::string> runArgumentsFor(const SweepPlan& plan, const SweepJob& job,
                                         const std::string& out_dir) {
  const SweepVariant& variant = plan.definition.variants[static_cast<std::size_t>(job.variant)];
  std::vector<std::string> args = {"run",   plan.definition.base, "--quiet",      "--out",
                                   out_dir, "--tracker",          variant.tracker};
  if (!plan.definition.tracker_config.empty()) {
    args.push_back("--tracker-config");
    args.push_back(plan.definition.tracker_config);
  }
  // "--set=k=v" so that a value starting with '-' is never taken for an option.
  for (const std::string& set : jobOverrides(plan, job)) args.push_back("--set=" + set);
  return args;
}

nlohmann::json toJson(const SweepPlan& plan) {
  const SweepDefinition& d = plan.definition;
  nlohmann::json grid = nlohmann::json::array(), random = nlohmann::json::array(),
                 variants = nlohmann::json::array(), jobs = nlohmann::json::array();
  for (const SweepAxis& a : d.grid) grid.push_back(toJson(a));
  for (const SweepRandomAxis& a : d.random)
    random.push_back({{"key", a.key}, {"lo", a.lo}, {"hi", a.hi}});
  for (const SweepVariant& v : d.variants)
    variants.push_back({{"name", v.name}, {"tracker", v.tracker}, {"sets", v.sets}});
  for (const SweepJob& j : plan.jobs)
    jobs.push_back({{"id", j.id},
                    {"point", j.point},
                    {"repeat", j.repeat},
                    {"variant", j.variant},
                    {"values", j.values},
                    {"seed", j.seed}});
  return {{"format", "aimloop-sweep-1"},
          {"base", d.base},
          {"sets", d.sets},
          {"tracker_config", d.tracker_config},
          {"grid", grid},
          {"random", random},
          {"samples", d.samples},
          {"repeats", d.repeats},
          {"variants", variants},
          {"base_seed", plan.base_seed},
          {"keys", plan.keys},
          {"points", plan.points},
          {"jobs", jobs}};
}

SweepPlan sweepPlanFromJson(const nlohmann::json& json, const std::string& origin) {
  try {
    if (json.at("format") != "aimloop-sweep-1")
      throw ConfigError(origin, "format", "expected \"aimloop-sweep-1\"");
    SweepPlan plan;
    SweepDefinition& d = plan.definition;
    d.base = json.at("base").get<std::string>();
    d.sets = json.at("sets").get<std::vector<std::string>>();
    d.tracker_config = json.at("tracker_config").get<std::string>();
    for (const auto& a : json.at("grid")) d.grid.push_back({a.at("key"), a.at("values")});
    for (const auto& a : json.at("random"))
      d.random.push_back({a.at("key"), a.at("lo"), a.at("hi")});
    d.samples = json.at("samples");
    d.repeats = json.at("repeats");
    for (const auto& v : json.at("variants"))
      d.variants.push_back({v.at("name"), v.at("tracker"), v.at("sets")});
    plan.base_seed = json.at("base_seed");
    plan.keys = json.at("keys").get<std::vector<std::string>>();
    plan.points = json.at("points");
    for (const auto& j : json.at("jobs")) {
      SweepJob job;
      job.id = j.at("id");
      job.point = j.at("point");
      job.repeat = j.at("repeat");
      job.variant = j.at("variant");
      job.values = j.at("values").get<std::vector<std::string>>();
      job.seed = j.at("seed");
      if (job.variant < 0 || job.variant >= static_cast<int>(d.variants.size()) ||
          job.values.size() != plan.keys.size())
        throw ConfigError(origin, "jobs", "job " + job.id + " does not match the variants or keys");
      plan.jobs.push_back(std::move(job));
    }
    return plan;
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(origin, "", std::string("not a sweep plan: ") + e.what());
  }
}

}  // namespace sim
