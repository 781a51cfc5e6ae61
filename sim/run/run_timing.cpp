#include "sim/run/run_timing.hpp"

#include <algorithm>

namespace sim {

void RunTiming::since(RunStage stage, Clock::time_point start) {
  add(stage, std::chrono::duration<double, std::milli>(Clock::now() - start).count());
}

double RunTiming::median(RunStage stage) const {
  std::vector<double> v = ms_[static_cast<std::size_t>(stage)];
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

nlohmann::json RunTiming::toJson(double wall_seconds, double sim_seconds) const {
  nlohmann::json timing = {{"wall_seconds", wall_seconds},
                           {"realtime_factor", wall_seconds > 0 ? sim_seconds / wall_seconds : 0.0},
                           {"render_ms_median", median(RunStage::Render)},
                           {"camera_model_ms_median", median(RunStage::CameraModel)},
                           {"ground_truth_ms_median", median(RunStage::GroundTruth)},
                           {"video_ms_median", median(RunStage::Video)},
                           {"chase_render_ms_median", median(RunStage::ChaseRender)},
                           {"tracker_ms_median", median(RunStage::Tracker)},
                           {"tracker_stage_ms_median",
                            {{"detect", median(RunStage::Detect)},
                             {"pnp", median(RunStage::Pnp)},
                             {"filter", median(RunStage::Filter)},
                             {"aim", median(RunStage::Aim)}}}};
  if (gl_renderer_) timing["gl_renderer"] = *gl_renderer_;
  return timing;
}

}  // namespace sim
