// What a sweep runs: swept keys, variants and repeats, expanded into a deterministic list of
// jobs (one closed-loop run each) with seeds derived from the point and the repeat index.
// The plan depends only on the sweep's arguments (and the base scenario's seed), so a
// resumed sweep, every shard of it and `aimloop merge` all agree on the same job list.
// Bad input throws tracker::ConfigError naming the option, e.g. "--grid: ...".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sim {

// A grid key with its values, each a YAML text as passed to `--set key=value`.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

// A key drawn uniformly in [lo, hi] for every random sample.
struct SweepRandomAxis {
  std::string key;
  double lo = 0.0;
  double hi = 0.0;
};

// One way of running every point: a tracker link and overrides (e.g. the estimator).
struct SweepVariant {
  std::string name;                // e.g. "armor_cv", "oracle"
  std::string tracker = "inproc";  // none, inproc, oracle
  std::vector<std::string> sets;   // "key=value" overrides
};

// The sweep as the command line gives it.
struct SweepDefinition {
  std::string base;                     // scenario path, as given
  std::vector<std::string> sets;        // overrides applied to every point, first
  std::string tracker_config;           // tracker config YAML ("" = default)
  std::vector<SweepAxis> grid;          // cartesian product, first key slowest
  std::vector<SweepRandomAxis> random;  // drawn per sample
  int samples = 0;                      // random samples per grid point (0: no random keys)
  int repeats = 1;
  std::vector<SweepVariant> variants;  // at least one
};

// One closed-loop run: a point (grid values + random sample), a repeat and a variant.
struct SweepJob {
  std::string id;  // folder name under DIR/points, e.g. "p00012-r1-v0"
  int point = 0;
  int repeat = 0;
  int variant = 0;
  std::vector<std::string> values;  // one YAML text per SweepPlan::keys entry
  uint64_t seed = 0;                // shared by the variants of one point and repeat
};

struct SweepPlan {
  SweepDefinition definition;
  uint64_t base_seed = 0;         // the base scenario's seed (after `sets`)
  std::vector<std::string> keys;  // grid keys, then random keys
  int points = 0;
  std::vector<SweepJob> jobs;  // ordered by point, repeat, variant
};

// `--shard K/N`: this process runs the point-repeats whose index is K modulo N.
struct SweepShard {
  int index = 0;
  int count = 1;
};

// "key=v1,v2,..." where each item is a YAML value (commas inside [], {} or quotes do not
// split) or a range "lo:hi:step" (hi included when a whole number of steps away).
SweepAxis parseSweepAxis(const std::string& text, const std::string& option);

// "key=lo:hi" with lo <= hi.
SweepRandomAxis parseRandomAxis(const std::string& text);

// "K/N" with 0 <= K < N.
SweepShard parseShard(const std::string& text);

// The variants: for each tracker link, the cartesian product of the `compare` axes.
// Links that run no tracker (oracle, none) ignore compared `tracker.*` keys, so they add
// one variant per combination of the other compared keys only.
std::vector<SweepVariant> makeVariants(const std::vector<std::string>& tracker_links,
                                       const std::vector<SweepAxis>& compare);

// splitmix64 of the base seed, the point index and the repeat index.
uint64_t derivePointSeed(uint64_t base_seed, int point, int repeat);

// Checks the definition, expands it and loads every distinct job's scenario (and tracker
// configuration) once, so a bad value is reported before anything runs.
SweepPlan planSweep(const SweepDefinition& definition);

bool inShard(const SweepPlan& plan, const SweepJob& job, const SweepShard& shard);

// The `--set` overrides of `job`, in the order they apply: the sweep's sets, the swept
// values, the variant's sets, then the seed.
std::vector<std::string> jobOverrides(const SweepPlan& plan, const SweepJob& job);

// The `aimloop run` arguments (after the program name) that run `job` into `out_dir`.
std::vector<std::string> runArgumentsFor(const SweepPlan& plan, const SweepJob& job,
                                         const std::string& out_dir);

// DIR/sweep.json: the whole plan, so that resuming, shards and merge can check they agree.
nlohmann::json toJson(const SweepPlan& plan);
SweepPlan sweepPlanFromJson(const nlohmann::json& json, const std::string& origin);

}  // namespace sim
