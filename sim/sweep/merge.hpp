// Combining the finished runs of one sweep (one folder, or the folders of its shards) into
// results.csv (one row a run: job, point, repeat, variant, seed, swept values, all
// metrics), summary.json (totals per variant and per point) and index.html. Only the
// deterministic parts of each result enter, so the same runs give the same bytes however
// they were sharded, interrupted or resumed.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/sweep/spec.hpp"

namespace sim {

struct SweepRow {
  const SweepJob* job = nullptr;
  nlohmann::json result;  // the run's result.json
};

struct SweepMergeReport {
  int runs_total = 0;
  int runs_found = 0;
  std::vector<std::string> missing;    // ids with no finished result in any folder
  std::vector<std::string> conflicts;  // ids found with different metrics in two folders
};

// Reads DIR/sweep.json of every folder (they must all be the same sweep) into `plan`.
SweepPlan readSweepPlan(const std::vector<std::string>& dirs);

// The finished runs of `plan` found in `dirs` (first folder wins), in job order. A result.json
// that does not validate (sim/sweep/result_check.hpp) throws ConfigError naming it.
std::vector<SweepRow> collectSweepRows(const SweepPlan& plan, const std::vector<std::string>& dirs,
                                       SweepMergeReport& report);

std::string sweepResultsCsv(const SweepPlan& plan, const std::vector<SweepRow>& rows);
nlohmann::json sweepSummary(const SweepPlan& plan, const std::vector<SweepRow>& rows,
                            const SweepMergeReport& report);

// Writes OUT/sweep.json, OUT/results.csv and OUT/summary.json; with `plot`, runs
// tools/plot_sweep on OUT (throws if it fails); then OUT/index.html with the plots there.
SweepMergeReport mergeSweepDirs(const std::vector<std::string>& dirs, const std::string& out_dir,
                                bool plot);

}  // namespace sim
