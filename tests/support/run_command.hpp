// Runs a shell command the way a user would and captures what it printed, for tests of
// the command-line programs (aimloop, armor_tracker).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace test_support {

struct Outcome {
  int status = -1;      // exit status, -1 when it did not exit normally
  std::string output;   // stdout and stderr together
};

inline Outcome runCommand(const std::string& command) {
  Outcome o;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return o;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), pipe)) o.output += buf.data();
  const int raw = ::pclose(pipe);
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return o;
}

}  // namespace test_support
