#include "sim/process/child_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <thread>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace sim {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;

void recordStopSignal(int sig) { g_stop_signal = sig; }

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

ExitStatus decode(int raw) {
  ExitStatus s;
  if (WIFEXITED(raw)) {
    s.exited = true;
    s.code = WEXITSTATUS(raw);
  } else if (WIFSIGNALED(raw)) {
    s.signal = WTERMSIG(raw);
  }
  return s;
}

void closeIfOpen(int fd) {
  if (fd >= 0) ::close(fd);
}

}  // namespace

std::string ExitStatus::describe() const {
  if (exited) return "exit status " + std::to_string(code);
  if (signal != 0) return std::string("killed by signal ") + ::strsignal(signal);
  return "ended with an unknown status";
}

ChildProcess::ChildProcess(const ChildOptions& options) {
  if (options.argv.empty()) throw std::invalid_argument("ChildProcess: empty argv");
  // Everything the child needs is prepared here: between fork and exec it may only make
  // async-signal-safe calls (the parent may have threads).
  std::vector<char*> argv;
  for (const std::string& a : options.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int out = -1;
  if (!options.output_path.empty()) {
    out = ::open(options.output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (out < 0) throw std::runtime_error(errnoText("cannot open " + options.output_path));
  }
  // The child writes execv's errno here; a successful exec closes it (O_CLOEXEC) unwritten.
  int exec_errno[2];
  if (::pipe2(exec_errno, O_CLOEXEC) != 0) {
    closeIfOpen(out);
    throw std::runtime_error(errnoText("pipe"));
  }
  const pid_t parent = ::getpid();

  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string why = errnoText("fork");
    closeIfOpen(out);
    ::close(exec_errno[0]);
    ::close(exec_errno[1]);
    throw std::runtime_error(why);
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    if (options.die_with_parent) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
    }
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (out >= 0) {
      ::dup2(out, STDOUT_FILENO);
      ::dup2(out, STDERR_FILENO);
    }
    ::execv(argv[0], argv.data());
    const int err = errno;
    [[maybe_unused]] const ssize_t n = ::write(exec_errno[1], &err, sizeof err);
    ::_exit(127);
  }
  // Also here, so the group exists before this returns whichever process runs first.
  ::setpgid(pid, pid);
  pid_ = pid;
  closeIfOpen(out);
  ::close(exec_errno[1]);
  int err = 0;
  ssize_t n;
  while ((n = ::read(exec_errno[0], &err, sizeof err)) < 0 && errno == EINTR) {
  }
  ::close(exec_errno[0]);
  if (n == static_cast<ssize_t>(sizeof err)) {
    wait();
    pid_ = -1;
    throw ChildExecError("cannot execute " + options.argv[0] + ": " + std::strerror(err));
  }
}

ChildProcess::~ChildProcess() {
  if (started() && (!status_ || groupAlive())) terminate();
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), status_(other.status_) {
  other.pid_ = -1;
  other.status_.reset();
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    if (started() && (!status_ || groupAlive())) terminate();
    pid_ = other.pid_;
    status_ = other.status_;
    other.pid_ = -1;
    other.status_.reset();
  }
  return *this;
}

std::optional<ExitStatus> ChildProcess::poll() {
  if (status_ || !started()) return status_;
  int raw = 0;
  const pid_t r = ::waitpid(pid_, &raw, WNOHANG);
  if (r == pid_) status_ = decode(raw);
  if (r < 0 && errno == ECHILD) status_ = ExitStatus{};  // reaped behind our back
  return status_;
}

ExitStatus ChildProcess::wait() {
  if (status_ || !started()) return status_.value_or(ExitStatus{});
  int raw = 0;
  pid_t r;
  while ((r = ::waitpid(pid_, &raw, 0)) < 0 && errno == EINTR) {
  }
  status_ = r == pid_ ? decode(raw) : ExitStatus{};
  return *status_;
}

std::optional<ExitStatus> ChildProcess::waitFor(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (!poll() && started() && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return poll();
}

bool ChildProcess::signalGroup(int sig) const { return started() && ::kill(-pid_, sig) == 0; }

bool ChildProcess::groupAlive() const {
  // A zombie still counts: it is alive until someone reaps it.
  return started() && (::kill(-pid_, 0) == 0 || errno == EPERM);
}

void ChildProcess::reapGroupMembers() {
  // The leader, and members reparented to us when this process is a child subreaper.
  int raw = 0;
  pid_t r;
  while ((r = ::waitpid(-pid_, &raw, WNOHANG)) > 0)
    if (r == pid_) status_ = decode(raw);
}

ExitStatus ChildProcess::terminate(std::chrono::milliseconds grace) {
  if (!started()) return ExitStatus{};
  reapGroupMembers();
  if (status_ && !groupAlive()) return *status_;
  signalGroup(SIGTERM);
  signalGroup(SIGCONT);  // a stopped process acts on SIGTERM only once continued
  const auto deadline = Clock::now() + grace;
  while (Clock::now() < deadline) {
    poll();
    reapGroupMembers();
    if (status_ && !groupAlive()) return *status_;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  signalGroup(SIGKILL);
  wait();
  // SIGKILL cannot be ignored: the rest of the group is gone as soon as it is reaped (by us,
  // or by whoever they were reparented to).
  const auto reaped = Clock::now() + std::chrono::seconds(1);
  while (groupAlive() && Clock::now() < reaped) {
    reapGroupMembers();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return *status_;
}

pid_t waitForAnyChild() {
  siginfo_t info{};
  while (::waitid(P_ALL, 0, &info, WEXITED | WNOWAIT) != 0)
    if (errno != EINTR) throw std::runtime_error(errnoText("waitid"));
  return info.si_pid;
}

void installStopSignalHandler() {
  struct sigaction action {};
  action.sa_handler = recordStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // poll() still returns EINTR, other calls carry on
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

int stopSignal() { return g_stop_signal; }

}  // namespace sim
