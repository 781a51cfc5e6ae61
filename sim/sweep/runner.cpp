#include "sim/sweep/runner.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/run/result_file.hpp"
#include "sim/sweep/progress.hpp"
#include "sim/sweep/result_check.hpp"
#include "tracker/core/strict_yaml.hpp"

namespace fs = std::filesystem;

namespace sim {
namespace {

std::optional<nlohmann::json> readJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

double metricOrZero(const nlohmann::json& result, const char* name) {
  const auto& metrics = result.at("metrics");
  const auto it = metrics.find(name);
  return it != metrics.end() && it->is_number() ? it->get<double>() : 0.0;
}

// Leftovers of a run killed while writing (result.json.tmp.<pid>): harmless, but untidy.
void removeStaleTempFiles(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename().string().rfind("result.json.tmp.", 0) == 0) fs::remove(entry.path(), ec);
}

// Starts `exe args...` with stdout and stderr into `log_path`. The child dies with the
// sweep (PR_SET_PDEATHSIG), so a killed sweep leaves no orphan runs behind.
pid_t spawnRun(const std::string& exe, const std::vector<std::string>& args, const std::string& log_path) {
  std::vector<std::string> argv_storage = {exe};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();

  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the sweep died before prctl took effect
    const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log >= 0) {
      ::dup2(log, STDOUT_FILENO);
      ::dup2(log, STDERR_FILENO);
    }
    ::execv(exe.c_str(), argv.data());
    std::fprintf(stderr, "cannot execute %s: %s\n", exe.c_str(), std::strerror(errno));
    ::_exit(127);
  }
  return pid;
}

std::string lastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string describeStatus(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + ::strsignal(WTERMSIG(status));
  return "stopped";
}

}  // namespace

std::string sweepPlanPath(const std::string& dir) { return (fs::path(dir) / "sweep.json").string(); }

std::string jobDir(const std::string& dir, const SweepJob& job) { return (fs::path(dir) / "points" / job.id).string(); }

std::string jobResultPath(const std::string& dir, const SweepJob& job) {
  return (fs::path(jobDir(dir, job)) / "result.json").string();
}

void claimSweepDir(const SweepPlan& plan, const std::string& dir) {
  fs::create_directories(fs::path(dir) / "points");
  const std::string path = sweepPlanPath(dir);
  const nlohmann::json wanted = toJson(plan);
  if (fs::exists(path)) {
    const std::optional<nlohmann::json> existing = readJsonFile(path);
    if (existing && *existing == wanted) return;
    if (existing)
      throw tracker::ConfigError(path, "", "this folder holds a different sweep (other base, keys, values, "
                                           "repeats or variants); resume it with its own arguments or use another --out");
    // Unreadable: can only be a file not written by us (ours are renamed in whole).
    throw tracker::ConfigError(path, "", "not a sweep plan (cannot parse it)");
  }
  writeJsonAtomically(path, wanted);
}

SweepRunReport runSweep(const SweepPlan& plan, const SweepRunOptions& options) {
  claimSweepDir(plan, options.out_dir);
  SweepRunReport report;
  std::vector<const SweepJob*> pending;
  double shots = 0.0, hits = 0.0;
  for (const SweepJob& job : plan.jobs) {
    if (!inShard(plan, job, options.shard)) continue;
    ++report.in_shard;
    const std::string path = jobResultPath(options.out_dir, job);
    const ResultFileCheck check = checkResultFile(path, plan, job);
    if (check.state == ResultFileCheck::State::kValid) {
      ++report.already_done;
      shots += metricOrZero(check.result, "shots");
      hits += metricOrZero(check.result, "hits");
      continue;
    }
    if (check.state == ResultFileCheck::State::kInvalid) {
      // Never trusted, never half kept: the run starts again from an empty folder.
      std::fprintf(stderr, "sweep: redoing %s: %s: %s\n", job.id.c_str(), path.c_str(), check.problem.c_str());
      std::error_code ec;
      fs::remove_all(jobDir(options.out_dir, job), ec);
      if (ec)
        throw tracker::ConfigError(jobDir(options.out_dir, job), "",
                                   "cannot clear it to redo run " + job.id + ": " + ec.message());
      ++report.redone;
    }
    pending.push_back(&job);
  }

  SweepProgress progress(report.in_shard, report.already_done, options.progress_terminal);
  progress.addFinished(shots, hits);
  if (!options.quiet) progress.start();

  std::map<pid_t, const SweepJob*> running;
  std::size_t next = 0;
  const std::size_t max_running = static_cast<std::size_t>(std::max(1, options.jobs));
  while (next < pending.size() || !running.empty()) {
    while (running.size() < max_running && next < pending.size()) {
      const SweepJob& job = *pending[next++];
      const std::string dir = jobDir(options.out_dir, job);
      fs::create_directories(dir);
      removeStaleTempFiles(dir);
      std::vector<std::string> args = runArgumentsFor(plan, job, dir);
      if (options.egl_device >= 0) {
        args.push_back("--egl-device");
        args.push_back(std::to_string(options.egl_device));
      }
      if (options.video) args.push_back("--video");
      running[spawnRun(options.aimloop_exe, args, (fs::path(dir) / "run.log").string())] = &job;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const SweepJob& job = *it->second;
    running.erase(it);
    // Exit 0 or 1: the run finished (its expectations held or not); anything else failed.
    const bool exited_ran = WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 1);
    const std::string path = jobResultPath(options.out_dir, job);
    const ResultFileCheck check = exited_ran ? checkResultFile(path, plan, job) : ResultFileCheck{};
    const bool ok = check.state == ResultFileCheck::State::kValid;
    if (ok) {
      ++report.ran;
    } else {
      report.failed.push_back(job.id);
      const std::string log = (fs::path(jobDir(options.out_dir, job)) / "run.log").string();
      if (options.progress_terminal && !options.quiet) std::fputc('\n', stderr);
      const std::string why =
          check.state == ResultFileCheck::State::kInvalid ? path + ": " + check.problem : lastLine(log);
      std::fprintf(stderr, "sweep: run %s failed (%s): %s (log: %s)\n", job.id.c_str(), describeStatus(status).c_str(),
                   why.c_str(), log.c_str());
    }
    if (!options.quiet)
      progress.runEnded(job.id, ok, ok ? metricOrZero(check.result, "shots") : 0.0,
                        ok ? metricOrZero(check.result, "hits") : 0.0);
  }
  if (!options.quiet) progress.finish();
  return report;
}

}  // namespace sim
