// Running a sweep: every job of this shard that has no finished result yet runs as a child
// process (`aimloop run ... --out DIR/points/<id>`), up to `jobs` at a time. A job is done
// when DIR/points/<id>/result.json exists and parses; the child writes it atomically, so a
// sweep killed at any moment (even SIGKILL) and started again with the same arguments runs
// only what is missing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/sweep/spec.hpp"

namespace sim {

struct SweepRunOptions {
  std::string out_dir;
  std::string aimloop_exe;  // the binary that runs each point (normally /proc/self/exe)
  int jobs = 1;             // parallel child processes
  SweepShard shard;
  bool progress_terminal = false;  // a redrawn progress line, else plain lines
  bool quiet = false;              // no progress at all
  int egl_device = -1;             // passed on to each run (does not change results)
  bool video = false;              // each run also writes its video.mp4
};

struct SweepRunReport {
  int in_shard = 0;      // jobs of this shard
  int already_done = 0;  // found finished on disk
  int ran = 0;           // run now and finished
  std::vector<std::string> failed;  // ids of runs that failed (their run.log says why)
};

std::string sweepPlanPath(const std::string& dir);       // DIR/sweep.json
std::string jobDir(const std::string& dir, const SweepJob& job);
std::string jobResultPath(const std::string& dir, const SweepJob& job);

// The job's result.json when it is finished (exists, parses, has metrics and the job's seed).
std::optional<nlohmann::json> finishedResult(const std::string& dir, const SweepJob& job);

// Writes DIR/sweep.json, or checks that the one there is the same sweep (ConfigError if not).
void claimSweepDir(const SweepPlan& plan, const std::string& dir);

SweepRunReport runSweep(const SweepPlan& plan, const SweepRunOptions& options);

}  // namespace sim
