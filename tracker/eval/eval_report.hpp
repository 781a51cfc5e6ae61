// tracker_eval's outputs: eval.json, the one-screen summary, and overlay PNGs of the worst
// frames (labels green, matched detections yellow, false alarms magenta, misses red).
#pragma once

#include <string>
#include <vector>

#include "tracker/eval/detector_eval.hpp"

namespace tracker::eval {

std::string evalJson(const EvalReport& report, const std::vector<std::string>& overlays);
std::string evalSummary(const EvalReport& report);

// The frames that went worst (most misses plus false alarms, then the largest keypoint
// error), at most `count`, best-scoring frames left out. Indices into report.frames.
std::vector<int> worstFrames(const EvalReport& report, int count);

// Writes DIR/worst/NN_STEM.png for each of `frames`; returns the paths relative to DIR.
std::vector<std::string> writeOverlays(const EvalReport& report, const std::vector<int>& frames,
                                       const std::string& out_dir);

}  // namespace tracker::eval
