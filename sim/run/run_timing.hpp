// A run's wall-clock record, one series per named stage: reported in result.json's
// `timing`, never used (the metrics do not depend on it).
#pragma once

#include <array>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sim {

enum class RunStage {
  Render,       // one sub-frame of the gimbal camera
  CameraModel,  // sub-frames to the sensor image
  GroundTruth,  // a frame's ground truth
  Video,        // overlays, chase view and encoding of one video frame
  ChaseRender,  // the chase camera's render
  Tracker,      // the link's answer to one frame
  Detect,
  Pnp,
  Filter,
  Aim,  // the tracker's own stages, as its diagnostics measured them
  kCount
};

class RunTiming {
 public:
  using Clock = std::chrono::steady_clock;

  void add(RunStage stage, double ms) { ms_[static_cast<std::size_t>(stage)].push_back(ms); }
  // One sample of `stage`, from `start` to now.
  void since(RunStage stage, Clock::time_point start);
  void setGlRenderer(std::string name) { gl_renderer_ = std::move(name); }

  // The `timing` object: wall time, realtime factor and each stage's median.
  nlohmann::json toJson(double wall_seconds, double sim_seconds) const;

 private:
  double median(RunStage stage) const;

  std::array<std::vector<double>, static_cast<std::size_t>(RunStage::kCount)> ms_;
  std::optional<std::string> gl_renderer_;  // none: no GL context
};

}  // namespace sim
