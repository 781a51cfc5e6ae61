// The chase camera of the debugging video: a free MuJoCo camera behind and above our robot,
// looking at a point between our robot and the enemy and pulled back until both are in
// frame. On top of the model's geoms it draws every projectile in flight (a bright sphere
// and a tracer trail of its recent positions) and a flash over a plate just hit.
// It only reads the world and the projectile field: rendering it never changes a run.
#pragma once

#include <functional>
#include <map>

#include <mujoco/mujoco.h>
#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace sim {

class OffscreenRenderer;
class ProjectileField;
class World;

// The chase camera's pose (world frame) and projection, as MuJoCo's free camera uses them.
struct ChaseCameraPose {
  mjvCamera camera;         // mjCAMERA_FREE: lookat, distance, azimuth, elevation
  Eigen::Vector3d eye;      // = lookat - distance * forward
  Eigen::Vector3d forward;  // unit, the viewing direction
  Eigen::Vector3d up;       // unit, image up
  double fovy_deg = 45.0;   // vertical field of view (the model's vis.global.fovy)

  // Image coordinates (u right, v down; the image's top-left corner is (0, 0), so pixel
  // (floor(u), floor(v)) holds the point) of a world point in a `size` image; false when the
  // point is not in front of the camera.
  bool project(const Eigen::Vector3d& p, cv::Size size, cv::Point2d& px) const;
};

class ChaseView {
 public:
  // Decoration colours (RGBA, emissive) and how long a hit flashes.
  static constexpr float kTracerRgba[4] = {0.35f, 1.0f, 0.35f, 1.0f};
  static constexpr float kFlashRgba[4] = {1.0f, 1.0f, 0.2f, 1.0f};
  static constexpr double kFlashSeconds = 0.15;
  static constexpr double kElevationDeg = -30.0;  // looking down
  static constexpr double kHeadRadius = 0.03;     // m, the projectile sphere (exaggerated)
  static constexpr double kTrailRadius = 0.012;   // m

  // `size`: the view in pixels; its width must be a multiple of 4 (OpenGL row alignment)
  // and it must fit the renderer's offscreen buffer when rendered.
  ChaseView(const World& world, cv::Size size);

  // Where the camera is for the world's current state.
  ChaseCameraPose pose(const World& world) const;
  // Renders the current state (world time) into `out` (BGR, size()). `edit`, when given,
  // runs on the finished scene just before it is drawn (e.g. to hide geoms in tests).
  void render(World& world, const ProjectileField& projectiles, OffscreenRenderer& renderer,
              cv::Mat& out, const std::function<void(mjvScene&)>& edit = {}) const;

  cv::Size size() const { return size_; }
  // The largest valid view no bigger than `bound` (width rounded down to a multiple of 4).
  static cv::Size fitting(cv::Size bound);

 private:
  void decorate(mjvScene& scene, const World& world, const ProjectileField& projectiles) const;

  cv::Size size_;
  std::map<int, const float*> tint_;  // model geom id -> body colour in the chase view
  int chassis_body_ = -1;
  double fovy_deg_ = 45.0;
};

}  // namespace sim
