// Starting and ending child processes (the tracker executable, sweep runs, the plot script):
// fork + execv without a shell, the child in a process group of its own so the whole group
// (the child and whatever it started) can be ended at once, and never an orphan left behind.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sim {

struct ChildOptions {
  // argv[0] is the program's path (no PATH search), the rest its arguments.
  std::vector<std::string> argv;
  // Non-empty: the child's stdout and stderr go to this file (created or truncated).
  std::string output_path;
  // The child gets SIGKILL when the thread that started it dies (PR_SET_PDEATHSIG), so a
  // killed parent leaves no orphan leader behind (its own children: see terminate()).
  bool die_with_parent = true;
};

// How a child ended.
struct ExitStatus {
  bool exited = false;  // exit() or return from main: code is valid
  int code = -1;
  int signal = 0;  // the signal that ended it, when !exited
  // "exit status 3", "killed by signal Killed".
  std::string describe() const;
};

// The program could not be executed (not found, not executable): distinct from a program that
// ran and exited with 127.
class ChildExecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ChildProcess {
 public:
  ChildProcess() = default;
  // Starts the child and returns once it has executed the program. Throws ChildExecError when
  // execv fails, std::runtime_error when fork or opening output_path fails.
  explicit ChildProcess(const ChildOptions& options);
  // Ends the whole group (terminate()) unless the child was already reaped.
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  // The child's pid, which is also its process group's id; -1 when not started.
  pid_t pid() const { return pid_; }
  // Reaps the child if it has ended; nullopt while it runs (or when not started).
  std::optional<ExitStatus> poll();
  // Blocks until the child ends.
  ExitStatus wait();
  // Waits at most `timeout` for the child to end; nullopt when it still runs.
  std::optional<ExitStatus> waitFor(std::chrono::milliseconds timeout);
  // Sends `sig` to every process of the child's group; false when none is left.
  bool signalGroup(int sig) const;
  // SIGTERM (and SIGCONT, so a stopped member gets it) to the group; after `grace`, SIGKILL to
  // whatever is left of it. Returns once the
  // child is reaped and no process of the group is alive (members that were reparented to this
  // process, as a child subreaper, are reaped too; elsewhere their new parent reaps them).
  ExitStatus terminate(std::chrono::milliseconds grace = std::chrono::milliseconds(1000));

 private:
  void reapGroupMembers();
  bool groupAlive() const;

  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
};

// Blocks until some child of this process has ended, without reaping it; returns its pid
// (then reap it through its ChildProcess, or waitpid for one started otherwise).
pid_t waitForAnyChild();

// SIGINT and SIGTERM to this process only record the signal (no SA_RESETHAND): code that waits on
// a child (the exe tracker link) checks stopSignal() and gives up, so the child is ended and
// cleaned up on the way out instead of being left behind.
void installStopSignalHandler();
// The SIGINT or SIGTERM received since installStopSignalHandler(); 0 when none.
int stopSignal();

}  // namespace sim
