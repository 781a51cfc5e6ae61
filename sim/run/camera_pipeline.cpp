#include "sim/run/camera_pipeline.hpp"

#include "sim/render/offscreen_renderer.hpp"
#include "sim/render/tracer_spheres.hpp"

#include <algorithm>

namespace sim {

namespace {

// Independent seeded streams, one per noise source (DESIGN.md).
constexpr uint64_t kCameraNoiseStream = 0x63616d6e;  // "camn"
constexpr uint64_t kFrameTimingStream = 0x63616d74;  // "camt"

}  // namespace

OwnTruth ownTruth(const World& world) {
  const Pose imu = world.imuPose();
  return {imu.R, imu.position};
}

CameraPipeline::CameraPipeline(const Scenario& scenario, OffscreenRenderer* renderer,
                               RunTiming& timing)
    : camera_(scenario.camera),
      schedule_(scenario.camera, deriveSeed(scenario.seed, kFrameTimingStream)),
      noise_rng_(deriveSeed(scenario.seed, kCameraNoiseStream)),
      renderer_(renderer),
      timing_(timing),
      tracer_(scenario.shooter.tracer) {
  startFrame();
}

void CameraPipeline::startFrame() {
  frame_ = schedule_.next();
  plan_.clear();
  for (double t : camera_.subframeTimes(frame_.exposure_mid)) plan_.push_back({t, false});
  for (double t : camera_.emitterSubframeTimes(frame_.exposure_mid)) plan_.push_back({t, true});
  std::stable_sort(plan_.begin(), plan_.end(),
                   [](const PlannedRender& a, const PlannedRender& b) { return a.t < b.t; });
  lit_taken_ = emitters_taken_ = 0;
  next_subframe_ = 0;
}

void CameraPipeline::capture(World& world, double t) {
  const double half_step = 0.5 * world.timestep();
  if (!truth_taken_ && frame_.exposure_mid <= t + half_step) {
    const auto start = RunTiming::Clock::now();
    truth_ = computeGroundTruth(world, camera_);
    timing_.since(RunStage::GroundTruth, start);
    own_ = ownTruth(world);
    truth_taken_ = true;
  }
  while (next_subframe_ < plan_.size() && plan_[next_subframe_].t <= t + half_step) {
    if (renderer_) {
      const auto start = RunTiming::Clock::now();
      // Into the previous frame's buffers (the camera model keeps none of them): no fresh
      // frame-sized allocation, whose first touch costs page faults, per render.
      const bool emit = plan_[next_subframe_].emitters;
      std::vector<cv::Mat>& buffers = emit ? emitter_subframes_ : subframes_;
      std::size_t& taken = emit ? emitters_taken_ : lit_taken_;
      if (taken == buffers.size()) buffers.emplace_back();
      cv::Mat& out = buffers[taken++];
      if (emit)
        renderer_->renderEmitters(
            world.mutableData(), out, false,
            projectiles_ ? tracerSpheres(tracer_, *projectiles_) : std::vector<EmitterSphere>());
      else
        renderer_->render(world.mutableData(), out);
      timing_.since(RunStage::Render, start);
    }
    ++next_subframe_;
  }
  if (next_subframe_ < plan_.size() || !truth_taken_) return;
  CapturedFrame frame{frame_, cv::Mat(), truth_, own_};
  if (renderer_) {
    const auto start = RunTiming::Clock::now();
    subframes_.resize(lit_taken_);  // no-op: every frame plans the same renders
    emitter_subframes_.resize(emitters_taken_);
    frame.image = camera_.expose(subframes_, emitter_subframes_, noise_rng_);
    timing_.since(RunStage::CameraModel, start);
  }
  pending_.push_back(std::move(frame));
  truth_taken_ = false;
  startFrame();
}

std::optional<CapturedFrame> CameraPipeline::nextDelivered(double t) {
  while (!pending_.empty() && pending_.front().timing.delivery <= t + 1e-9) {
    CapturedFrame f = std::move(pending_.front());
    pending_.pop_front();
    if (!f.timing.dropped) return f;
  }
  return std::nullopt;
}

}  // namespace sim
