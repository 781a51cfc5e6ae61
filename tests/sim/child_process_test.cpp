// ChildProcess with real processes (/bin/sh): exit status, capture, exec failure, and ending a
// whole process group, including a grandchild that ignores SIGTERM.
#include "sim/process/child_process.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <sys/prctl.h>
#include <unistd.h>

namespace sim {
namespace {

namespace fs = std::filesystem;

class ChildProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Orphaned grandchildren are reparented to us, not to an init that might never reap them
    // (containers), so "no process of the group is left" can be checked exactly.
    ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
    char tmpl[] = "/tmp/child_process_test.XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }

  static ChildOptions shell(const std::string& script, const std::string& output = "") {
    ChildOptions o;
    o.argv = {"/bin/sh", "-c", script};
    o.output_path = output;
    return o;
  }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // The pid such a line wrote to `p`, once it has.
  // A script line that writes the pid of the background job it just started to `p`, in whole.
  static std::string publishPid(const fs::path& p) {
    return "echo $! > " + p.string() + ".tmp; mv " + p.string() + ".tmp " + p.string();
  }
  static pid_t waitForPid(const fs::path& p) {
    for (int i = 0; i < 500 && !fs::exists(p); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return static_cast<pid_t>(std::atoi(slurp(p).c_str()));
  }
  static bool processGone(pid_t pid, bool group) {
    return ::kill(group ? -pid : pid, 0) == -1 && errno == ESRCH;
  }

  fs::path dir_;
};

TEST_F(ChildProcessTest, ReportsTheExitStatus) {
  ChildProcess child(shell("exit 3"));
  const ExitStatus s = child.wait();
  EXPECT_TRUE(s.exited);
  EXPECT_EQ(s.code, 3);
  EXPECT_EQ(s.describe(), "exit status 3");
  EXPECT_EQ(ChildProcess(shell("true")).wait().code, 0);
}

TEST_F(ChildProcessTest, ReportsTheSignalThatEndedIt) {
  ChildProcess child(shell("kill -KILL $$"));
  const ExitStatus s = child.wait();
  EXPECT_FALSE(s.exited);
  EXPECT_EQ(s.signal, SIGKILL);
}

TEST_F(ChildProcessTest, CapturesStdoutAndStderrToAFile) {
  const fs::path log = dir_ / "out.log";
  ChildProcess child(shell("echo out; echo err >&2; exit 5", log.string()));
  EXPECT_EQ(child.wait().code, 5);
  EXPECT_EQ(slurp(log), "out\nerr\n");
}

TEST_F(ChildProcessTest, ExecFailureIsAnErrorNotAnExitStatus) {
  ChildOptions o;
  o.argv = {(dir_ / "no-such-program").string(), "--help"};
  try {
    ChildProcess child(o);
    FAIL() << "started a program that does not exist";
  } catch (const ChildExecError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-program: No such file or directory"),
              std::string::npos)
        << e.what();
  }
  // A program that runs and exits 127 is just that.
  ChildProcess exits127(shell("exit 127"));
  EXPECT_EQ(exits127.wait().code, 127);
}

TEST_F(ChildProcessTest, ChildLeadsItsOwnProcessGroup) {
  const fs::path pgid = dir_ / "pgid";
  ChildProcess child(shell("cut -d' ' -f5 /proc/$$/stat > " + pgid.string()));
  ASSERT_EQ(child.wait().code, 0);
  EXPECT_EQ(std::atoi(slurp(pgid).c_str()), child.pid());
  EXPECT_NE(child.pid(), ::getpgrp());
}

TEST_F(ChildProcessTest, TerminateKillsAGroupThatIgnoresSigterm) {
  // The shell and its background grandchild both ignore SIGTERM (the trap is inherited).
  const fs::path gc = dir_ / "grandchild";
  ChildProcess child(shell("trap '' TERM; sleep 60 & " + publishPid(gc) + "; wait"));
  const pid_t grandchild = waitForPid(gc);
  ASSERT_GT(grandchild, 0);
  ASSERT_EQ(::getpgid(grandchild), child.pid());
  ASSERT_FALSE(child.waitFor(std::chrono::milliseconds(0)));

  const ExitStatus s = child.terminate(std::chrono::milliseconds(200));
  EXPECT_FALSE(s.exited);
  EXPECT_EQ(s.signal, SIGKILL);  // SIGTERM was ignored
  EXPECT_TRUE(processGone(child.pid(), true)) << "a process of the group is still alive";
  EXPECT_TRUE(processGone(grandchild, false));
}

TEST_F(ChildProcessTest, TerminateEndsAChildThatHonoursSigterm) {
  ChildProcess child(shell("exec sleep 60"));
  const ExitStatus s = child.terminate(std::chrono::seconds(10));
  EXPECT_EQ(s.signal, SIGTERM);
  EXPECT_TRUE(processGone(child.pid(), true));
}

TEST_F(ChildProcessTest, DestructionLeavesNoProcessOfTheGroup) {
  const fs::path gc = dir_ / "grandchild";
  pid_t pgid = -1;
  {
    ChildProcess child(shell("sleep 60 & " + publishPid(gc) + "; wait"));
    pgid = child.pid();
    ASSERT_GT(waitForPid(gc), 0);
  }
  EXPECT_TRUE(processGone(pgid, true));
}

TEST_F(ChildProcessTest, DestructionAfterExitEndsALeftoverGrandchild) {
  // The leader exits at once; its grandchild stays in the group until the object goes.
  const fs::path gc = dir_ / "grandchild";
  pid_t pgid = -1;
  {
    ChildProcess child(shell("sleep 60 & " + publishPid(gc)));
    pgid = child.pid();
    ASSERT_EQ(child.wait().code, 0);
    ASSERT_GT(waitForPid(gc), 0);
    EXPECT_FALSE(processGone(pgid, true));
  }
  EXPECT_TRUE(processGone(pgid, true));
}

TEST_F(ChildProcessTest, WaitForAnyChildNamesTheOneThatEnded) {
  ChildProcess slow(shell("exec sleep 60"));
  ChildProcess quick(shell("exit 4"));
  EXPECT_EQ(waitForAnyChild(), quick.pid());
  EXPECT_EQ(quick.wait().code, 4);  // not reaped by waitForAnyChild
  EXPECT_FALSE(slow.poll());
}

}  // namespace
}  // namespace sim
