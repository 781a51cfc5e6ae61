// Runs a shell command the way a user would and captures what it printed, for tests of
// the command-line programs (aimloop, armor_tracker).
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/process/child_process.hpp"

namespace test_support {

struct Outcome {
  int status = -1;     // exit status, -1 when it did not exit normally
  std::string output;  // stdout and stderr together
};

inline Outcome runCommand(const std::string& command) {
  Outcome o;
  char path[] = "/tmp/run_command.XXXXXX";
  const int fd = ::mkstemp(path);
  if (fd < 0) return o;
  ::close(fd);
  sim::ChildOptions options;
  options.argv = {"/bin/sh", "-c", command};
  options.output_path = path;
  try {
    const sim::ExitStatus status = sim::ChildProcess(options).wait();
    o.status = status.exited ? status.code : -1;
  } catch (const std::exception&) {
    ::unlink(path);
    return o;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  o.output = text.str();
  ::unlink(path);
  return o;
}

}  // namespace test_support
