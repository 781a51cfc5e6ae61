// Progress of a sweep on stderr: on a terminal one line redrawn in place (a bar, points
// done, hit rate so far, ETA); otherwise one plain line per finished run. Wall clock is
// only reported here, never used to decide anything.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace sim {

class SweepProgress {
 public:
  // `total` runs in this share, `already_done` of them found finished on disk.
  SweepProgress(int total, int already_done, bool terminal, std::FILE* out = stderr);

  // Counts the shots and hits of a run found finished on disk (before anything runs).
  void addFinished(double shots, double hits);

  // A run of this session ended; `ok` false when it failed.
  void runEnded(const std::string& id, bool ok, double shots, double hits);

  void start();   // prints the first line
  void finish();  // ends the terminal line

  std::string line() const;  // what the next report says (without bar on a plain stream)

 private:
  void print(const std::string& what);

  int total_;
  int done_;
  int ran_ = 0;
  int failed_ = 0;
  double shots_ = 0.0;
  double hits_ = 0.0;
  bool terminal_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace sim
