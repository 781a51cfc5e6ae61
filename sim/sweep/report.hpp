// A sweep's human-readable outputs: the plots (made by tools/plot_sweep, Python with
// matplotlib) and DIR/index.html, a static page with the plots, the totals and the table.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/sweep/merge.hpp"

namespace sim {

// tools/plot_sweep of this source tree; the environment variable AIMLOOP_PLOT_SWEEP wins.
std::string plotScriptPath();

// Runs the plot script on `dir` (it writes DIR/plots/*.png). Throws std::runtime_error
// when it cannot be run or fails.
void runPlotScript(const std::string& dir);

// The PNGs in DIR/plots, as paths relative to DIR, sorted.
std::vector<std::string> plotFiles(const std::string& dir);

std::string sweepIndexHtml(const SweepPlan& plan, const std::vector<SweepRow>& rows,
                           const nlohmann::json& summary, const std::vector<std::string>& plots);

}  // namespace sim
