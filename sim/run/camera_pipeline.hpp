// The gimbal camera from scene to tracker: the frame schedule, the sub-frames rendered over
// each exposure, the camera model that turns them into the sensor image, the ground truth
// at mid-exposure, and the wait until the frame's delivery time.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/run/metrics.hpp"
#include "sim/run/run_timing.hpp"
#include "sim/sensors/camera_model.hpp"
#include "sim/sensors/frame_schedule.hpp"
#include "sim/sensors/ground_truth.hpp"
#include "sim/world/world.hpp"

namespace sim {

class OffscreenRenderer;
class ProjectileField;

// Truth about our own robot now (its IMU's pose).
OwnTruth ownTruth(const World& world);

// A frame and what was true when it was taken.
struct CapturedFrame {
  FrameTiming timing;
  cv::Mat image;  // empty without a renderer
  FrameGroundTruth truth;
  OwnTruth own;
};

class CameraPipeline {
 public:
  // `renderer` null: frames carry no image (a link that needs none); it and `timing` must
  // outlive the pipeline.
  CameraPipeline(const Scenario& scenario, OffscreenRenderer* renderer, RunTiming& timing);

  // At each physics step t: renders the sub-frames whose time falls in this step (nearest
  // step) and takes the ground truth at the step nearest mid-exposure.
  void capture(World& world, double t);
  // Our projectiles in flight, drawn into the emitter pass when shooter.tracer.enabled
  // (sim/render/tracer_spheres.hpp); `field` must outlive the pipeline; null: none drawn.
  void showProjectiles(const ProjectileField* field) { projectiles_ = field; }
  // The next frame delivered by t, in order; dropped frames are skipped.
  std::optional<CapturedFrame> nextDelivered(double t);

 private:
  void startFrame();

  CameraModel camera_;
  FrameSchedule schedule_;
  std::mt19937_64 noise_rng_;
  OffscreenRenderer* renderer_;
  RunTiming& timing_;
  TracerSpec tracer_;
  const ProjectileField* projectiles_ = nullptr;

  // One render to take during the exposure: the lit scene or the emitter pass.
  struct PlannedRender {
    double t;
    bool emitters;
  };

  FrameTiming frame_;                                   // being exposed
  std::vector<PlannedRender> plan_;                     // in time order
  std::vector<cv::Mat> subframes_, emitter_subframes_;  // reused frame to frame
  std::size_t lit_taken_ = 0, emitters_taken_ = 0;      // rendered for this frame
  std::size_t next_subframe_ = 0;
  bool truth_taken_ = false;
  FrameGroundTruth truth_;
  OwnTruth own_;
  std::deque<CapturedFrame> pending_;  // exposed, waiting for delivery
};

}  // namespace sim
