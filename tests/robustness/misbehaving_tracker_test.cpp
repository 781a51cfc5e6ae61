// `aimloop run --tracker exe:SCRIPT` against trackers that misbehave: one that never connects
// (sleeps, writes garbage to the pty, ignores SIGTERM, exits 1 at once), connects and never
// reads, reads and never answers, answers garbage, crashes after 3 frames, stops itself
// (SIGSTOP) after 3 frames. Each must fail the run with status 3 within 15 s (the link's 10 s
// limit plus 1 s for SIGTERM to be ignored), and leave no process of the tracker's group
// alive and nothing in TMPDIR (the socket folder). SIGTERM and SIGINT to aimloop mid-run end it
// with 143 / 130, the same way clean. And a tracker whose serial bytes run ahead of its acks
// still completes the run. The cases run in parallel threads (most only wait).
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "sim/process/child_process.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kAimloop = std::string(AIMLOOP_BIN_DIR) + "/aimloop";
const std::string kSmoke = std::string(AIMLOOP_SOURCE_DIR) + "/scenarios/smoke.yaml";

// A minimal frame-stream client (docs/simlink.md) with one way of misbehaving, MODE.
const char* kFakeTracker = R"(#!/usr/bin/python3
import os, signal, socket, struct, sys, time
MODE, PID_FILE = sys.argv[1], sys.argv[2]
with open(PID_FILE + ".tmp", "w") as f:
    f.write(str(os.getpid()))
os.rename(PID_FILE + ".tmp", PID_FILE)
args = sys.argv[3:]
path = args[args.index("--camera") + 1][len("sim:"):]
serial = args[args.index("--serial") + 1]
HEADER = struct.Struct("<IHHIIIIqqII")
if MODE == "garbage":
    fd = os.open(serial, os.O_RDWR | os.O_NOCTTY)
    os.write(fd, bytes(range(256)) * 4)
if MODE == "late":
    fd = os.open(serial, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
    written = 0
s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
s.connect(path)
if MODE == "noread":
    time.sleep(60)
def read(n):
    out = b""
    while len(out) < n:
        chunk = s.recv(n - len(out))
        if not chunk:
            sys.exit(0)
        out += chunk
    return out
frames = 0
while True:
    h = HEADER.unpack(read(HEADER.size))
    read(h[9] * 16 + h[4] * h[5] * 3)
    if MODE == "noanswer":
        continue
    if MODE == "garbage":
        s.sendall(b"\xde\xad\xbe\xef" * 4)
        time.sleep(60)
    counted = 0
    if MODE == "late":
        try:
            while os.read(fd, 4096):
                pass
        except BlockingIOError:
            pass
        # 10 bytes (no 0xA5: nothing the MCU decodes), the last 5 for the next ack: as if
        # written after this one.
        written += os.write(fd, b"\x00" * 10)
        counted = written - 5
    s.sendall(struct.pack("<IIII", 0x4B4D4941, h[3], counted, 0))
    frames += 1
    if frames == 3 and MODE == "crash":
        sys.exit(1)
    if frames == 3 and MODE == "stop":
        os.kill(os.getpid(), signal.SIGSTOP)
)";

struct Case {
  std::string name;
  std::string script;  // the tracker: sh, or the fake tracker with a mode
};

struct TrackerRun {
  std::string name;
  int status = -1;  // exit code; -1: did not exit on its own
  double seconds = 0;
  pid_t tracker = 0;  // the tracker's pid, also its process group's id
  pid_t aimloop = 0;
  std::string output;
  fs::path tmpdir;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool gone(pid_t pid_or_group) { return ::kill(pid_or_group, 0) == -1 && errno == ESRCH; }

class MisbehavingTrackerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/misbehaving_tracker_test.XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    std::ofstream(dir_ / "fake_tracker.py") << kFakeTracker;
    fs::permissions(dir_ / "fake_tracker.py", fs::perms::owner_all);
    // Files an older aimloop left in /tmp (their pids may come round again) are not ours.
    for (const fs::directory_entry& e : fs::directory_iterator("/tmp"))
      stale_in_tmp_.insert(e.path().filename().string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path caseDir(const std::string& name) const { return dir_ / name; }

  // The script `exe:` points at; pid_file gets the tracker's pid ($$ then exec: no grandchild).
  std::string shellTracker(const std::string& name, const std::string& body) const {
    const fs::path pid = caseDir(name) / "pid";
    return "#!/bin/sh\necho $$ > " + pid.string() + ".tmp; mv " + pid.string() + ".tmp " +
           pid.string() + "\n" + body + "\n";
  }
  std::string fakeTracker(const std::string& name, const std::string& mode) const {
    return "#!/bin/sh\nexec " + (dir_ / "fake_tracker.py").string() + " " + mode + " " +
           (caseDir(name) / "pid").string() + " \"$@\"\n";
  }

  // Writes every case's script before any case starts: a script still open for writing in
  // one thread while another forks would be inherited, and exec fails with ETXTBSY.
  void prepare(const std::vector<Case>& cases) const {
    for (const Case& c : cases) {
      fs::create_directories(caseDir(c.name) / "tmp");
      const fs::path script = caseDir(c.name) / "tracker.sh";
      std::ofstream(script) << c.script;
      fs::permissions(script, fs::perms::owner_all);
    }
  }

  // Starts aimloop on the (prepared) case's tracker with TMPDIR a fresh empty folder;
  // `signal_after` (non-zero) sends that signal to aimloop 1 s after the tracker has written
  // its pid.
  TrackerRun run(const Case& c, int signal_after = 0) const {
    TrackerRun r;
    r.name = c.name;
    const fs::path d = caseDir(c.name);
    r.tmpdir = d / "tmp";
    const fs::path script = d / "tracker.sh";
    sim::ChildOptions o;
    // 320 x 256: a frame (240 KiB) still outgrows the socket's buffer (208 KiB by default).
    o.argv = {"/usr/bin/env", "TMPDIR=" + r.tmpdir.string(),
              kAimloop,       "run",
              kSmoke,         "--quiet",
              "--tracker",    "exe:" + script.string(),
              "--out",        (d / "out").string(),
              "--set",        "duration=1",
              "--set",        "camera.width=320",
              "--set",        "camera.height=256"};
    o.output_path = (d / "aimloop.log").string();
    using Clock = std::chrono::steady_clock;
    const Clock::time_point t0 = Clock::now();
    sim::ChildProcess aimloop(o);
    r.aimloop = aimloop.pid();
    // Timed from the tracker's start: loading the scenario is no part of the limit (and
    // slow with every case starting at once on 2 cores).
    std::optional<Clock::time_point> tracker_started, signalled;
    std::optional<sim::ExitStatus> s;
    // Far beyond the limit, so a hang fails the test instead of blocking it.
    while (!(s = aimloop.waitFor(std::chrono::milliseconds(10))) &&
           Clock::now() - t0 < std::chrono::seconds(60)) {
      if (!tracker_started && fs::exists(d / "pid")) tracker_started = Clock::now();
      if (signal_after != 0 && tracker_started && !signalled &&
          Clock::now() - *tracker_started > std::chrono::seconds(1)) {
        ::kill(aimloop.pid(), signal_after);
        signalled = Clock::now();
      }
    }
    r.seconds = std::chrono::duration<double>(Clock::now() - tracker_started.value_or(t0)).count();
    if (s && s->exited) r.status = s->code;
    r.tracker = static_cast<pid_t>(std::atoi(slurp(d / "pid").c_str()));
    r.output = slurp(d / "aimloop.log");
    return r;
  }

  void expectCleanFailure(const TrackerRun& r, int status) const {
    SCOPED_TRACE(r.name + ":\n" + r.output);
    EXPECT_EQ(r.status, status);
    EXPECT_LT(r.seconds, 15.0);
    ASSERT_GT(r.tracker, 0) << "the tracker never wrote its pid";
    EXPECT_TRUE(gone(r.tracker)) << "tracker " << r.tracker << " still alive";
    EXPECT_TRUE(gone(-r.tracker)) << "a process of group " << r.tracker << " still alive";
    EXPECT_TRUE(fs::is_empty(r.tmpdir))
        << "left in TMPDIR: " << fs::directory_iterator(r.tmpdir)->path();
    // Nor anything where the socket used to go.
    const std::string prefix = "aimloop-" + std::to_string(r.aimloop) + "-";
    for (const fs::directory_entry& e : fs::directory_iterator("/tmp")) {
      const std::string name = e.path().filename().string();
      if (stale_in_tmp_.count(name) == 0) {
        EXPECT_NE(name.rfind(prefix, 0), 0u) << "left behind: " << e.path();
      }
    }
  }

  fs::path dir_;
  std::set<std::string> stale_in_tmp_;
};

TEST_F(MisbehavingTrackerTest, EachFailsTheRunWithStatus3AndLeavesNoProcessNorSocket) {
  const std::vector<Case> cases = {
      {"never_connects", shellTracker("never_connects", "exec sleep 60")},
      {"garbage_on_pty",
       shellTracker("garbage_on_pty", "head -c 4096 /dev/urandom > \"$4\"; exec sleep 60")},
      {"ignores_sigterm", shellTracker("ignores_sigterm", "trap '' TERM; exec sleep 60")},
      {"exits_at_once", shellTracker("exits_at_once", "exit 1")},
      {"connects_never_reads", fakeTracker("connects_never_reads", "noread")},
      {"reads_never_answers", fakeTracker("reads_never_answers", "noanswer")},
      {"answers_garbage", fakeTracker("answers_garbage", "garbage")},
      {"crashes_after_3_frames", fakeTracker("crashes_after_3_frames", "crash")},
      {"stops_after_3_frames", fakeTracker("stops_after_3_frames", "stop")},
  };
  prepare(cases);
  std::vector<std::future<TrackerRun>> runs;
  for (const Case& c : cases)
    runs.push_back(std::async(std::launch::async, [this, c] { return run(c); }));
  for (auto& f : runs) {
    const TrackerRun r = f.get();
    std::printf("%-24s status %d, %.1f s after the tracker started\n", r.name.c_str(), r.status,
                r.seconds);
    expectCleanFailure(r, 3);
    if (r.name == "exits_at_once" || r.name == "crashes_after_3_frames") {
      EXPECT_NE(r.output.find("exited with status 1"), std::string::npos) << r.output;
    } else if (r.name == "connects_never_reads" || r.name == "stops_after_3_frames") {
      EXPECT_NE(r.output.find("stopped reading its frame stream"), std::string::npos) << r.output;
    } else if (r.name != "answers_garbage") {
      EXPECT_NE(r.output.find("within 10 s"), std::string::npos) << r.name << ": " << r.output;
    }
  }
}

TEST_F(MisbehavingTrackerTest, SigtermOrSigintToAimloopEndsTheTrackerAndRemovesTheSocket) {
  // Mid-run: the tracker reads frames and never answers, aimloop waits for the ack.
  const Case term{"sigterm", fakeTracker("sigterm", "noanswer")};
  const Case intr{"sigint", fakeTracker("sigint", "noanswer")};
  prepare({term, intr});
  auto a = std::async(std::launch::async, [&] { return run(term, SIGTERM); });
  auto b = std::async(std::launch::async, [&] { return run(intr, SIGINT); });
  const TrackerRun rt = a.get(), ri = b.get();
  expectCleanFailure(rt, 128 + SIGTERM);
  expectCleanFailure(ri, 128 + SIGINT);
  EXPECT_NE(rt.output.find("stopped by SIGTERM"), std::string::npos) << rt.output;
  EXPECT_NE(ri.output.find("stopped by SIGINT"), std::string::npos) << ri.output;
}

// The simulator reads the pty up to the ack's count and no further: bytes beyond it (here 5
// of every 10, which the next ack counts) wait for the next frame instead of failing the run.
TEST_F(MisbehavingTrackerTest, BytesBeyondTheAcksCountGoWithTheNextFrame) {
  const Case late{"late_bytes", fakeTracker("late_bytes", "late")};
  prepare({late});
  const TrackerRun r = run(late);
  SCOPED_TRACE(r.output);
  EXPECT_TRUE(r.status == 0 || r.status == 1) << r.status;  // it never aims: expectations may fail
  const std::string result = slurp(caseDir("late_bytes") / "out" / "result.json");
  EXPECT_NE(result.find("\"frames\": 100"), std::string::npos) << result.substr(0, 400);
  EXPECT_TRUE(gone(-r.tracker));
  EXPECT_TRUE(fs::is_empty(r.tmpdir));
}

}  // namespace
