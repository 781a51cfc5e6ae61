// Running a sweep: every job of this shard that has no finished result yet runs as a child
// process (`aimloop run ... --out DIR/points/<id>`), up to `jobs` at a time. A job is done
// when DIR/points/<id>/result.json validates (sim/sweep/result_check.hpp); the child writes
// it atomically, so a sweep killed at any moment (even SIGKILL) and started again with the
// same arguments runs only what is missing. A result that does not validate is reported and
// its run redone in a cleared folder.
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
  int in_shard = 0;                 // jobs of this shard
  int already_done = 0;             // found finished on disk
  int redone = 0;                   // found with a result that does not validate, so run again
  int ran = 0;                      // run now and finished
  std::vector<std::string> failed;  // ids of runs that failed (their run.log says why)
};

std::string sweepPlanPath(const std::string& dir);  // DIR/sweep.json
std::string jobDir(const std::string& dir, const SweepJob& job);
std::string jobResultPath(const std::string& dir, const SweepJob& job);

// Writes DIR/sweep.json, or checks that the one there is the same sweep (ConfigError if not).
void claimSweepDir(const SweepPlan& plan, const std::string& dir);

SweepRunReport runSweep(const SweepPlan& plan, const SweepRunOptions& options);

}  // namespace sim
