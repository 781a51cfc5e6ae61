#include "sim/render/chase_view.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "sim/plant/projectile_field.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/world/robot_mjcf.hpp"
#include "sim/world/world.hpp"
#include "tracker/core/angles.hpp"

namespace sim {

namespace {

using tracker::kDegToRad;
constexpr double kLookatHeight = 0.3;  // m, between the chassis tops and the gimbals
// Look-at candidates: this far along the way from our robot to the enemy.
constexpr double kLookatFractionMin = 0.3, kLookatFractionMax = 0.9;
constexpr int kLookatCandidates = 13;
// The scene's lights suit the gimbal camera's short exposure (only light bars stand out);
// the chase view lights its own copy brighter and tints the robots' bodies in team colours.
constexpr float kHeadlightAmbient = 0.35f, kHeadlightDiffuse = 0.55f;
constexpr float kRedBody[4] = {0.62f, 0.32f, 0.3f, 1.0f};
constexpr float kBlueBody[4] = {0.3f, 0.4f, 0.68f, 1.0f};
constexpr double kFrameFraction = 0.9;  // key points stay inside 90 % of the half-image
constexpr double kDistanceStep = 0.05;  // m, pull-back step while framing
constexpr int kMaxPullBackSteps = 400;
constexpr int kTrailStride = 4;  // trail samples per drawn segment

// Points that must be in frame: a box around each robot (floor to top, +-radius sideways).
void robotKeyPoints(const Eigen::Vector2d& xy, double radius, double top,
                    std::vector<Eigen::Vector3d>& out) {
  for (const double dx : {-radius, radius})
    for (const double dy : {-radius, radius})
      for (const double z : {0.0, top}) out.emplace_back(xy.x() + dx, xy.y() + dy, z);
}

// The next free geom of the scene, initialised as a self-lit decoration; null when full.
mjvGeom* addDecoration(mjvScene& scene, int type, const mjtNum size[3], const mjtNum pos[3],
                       const mjtNum mat[9], const float rgba[4]) {
  if (scene.ngeom >= scene.maxgeom) return nullptr;
  mjvGeom* g = scene.geoms + scene.ngeom++;
  mjv_initGeom(g, type, size, pos, mat, rgba);
  g->category = mjCAT_DECOR;
  g->emission = 1.0f;
  g->specular = 0.0f;
  g->reflectance = 0.0f;
  return g;
}

void addSegment(mjvScene& scene, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                const float rgba[4]) {
  if ((b - a).norm() < 1e-6) return;
  if (mjvGeom* g = addDecoration(scene, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba))
    mjv_makeConnector(g, mjGEOM_CAPSULE, radius, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
}

}  // namespace

bool ChaseCameraPose::project(const Eigen::Vector3d& p, cv::Size size, cv::Point2d& px) const {
  const Eigen::Vector3d d = p - eye;
  const double depth = d.dot(forward);
  if (depth <= 1e-9) return false;
  const Eigen::Vector3d right = forward.cross(up);
  const double f = 0.5 * size.height / std::tan(0.5 * fovy_deg * kDegToRad);
  px.x = 0.5 * size.width + f * d.dot(right) / depth;
  px.y = 0.5 * size.height - f * d.dot(up) / depth;
  return true;
}

ChaseView::ChaseView(const World& world, cv::Size size) : size_(size) {
  if (size.width < 16 || size.height < 16 || size.width % 4 != 0) {
    throw std::invalid_argument(
        fmt::format("chase view: size must be at least 16x16 px with a width that is a multiple of "
                    "4, got {}x{}",
                    size.width, size.height));
  }
  chassis_body_ = mj_name2id(world.model(), mjOBJ_BODY, mjcf::kChassisBody);
  if (chassis_body_ < 0) throw std::invalid_argument("chase view: model has no body 'chassis'");
  fovy_deg_ = world.model()->vis.global.fovy;
  const mjModel* m = world.model();
  const bool enemy_red = world.scenario().enemy.color == tracker::Color::Red;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    const std::string n = name ? name : "";
    if (m->geom_group[g] == mjcf::kOurRobotGroup) tint_[g] = enemy_red ? kBlueBody : kRedBody;
    if (n == "enemy_chassis" || n == "enemy_turret" || n == "enemy2_chassis" ||
        n == "enemy2_turret")
      tint_[g] = enemy_red ? kRedBody : kBlueBody;
  }
}

cv::Size ChaseView::fitting(cv::Size bound) { return {bound.width / 4 * 4, bound.height}; }

ChaseCameraPose ChaseView::pose(const World& world) const {
  const mjtNum* chassis = world.data()->xpos + 3 * chassis_body_;
  const Eigen::Vector2d ours(chassis[0], chassis[1]);
  const Eigen::Vector2d enemy = world.enemyState().position;
  const Scenario& sc = world.scenario();

  Eigen::Vector2d along = enemy - ours;
  const double separation = along.norm();
  along = separation > 1e-6 ? Eigen::Vector2d(along / separation) : Eigen::Vector2d::UnitX();

  std::vector<Eigen::Vector3d> keys;
  robotKeyPoints(ours, 0.25, sc.gimbal.pivot_height + 0.05, keys);
  // Every enemy robot in the frame; the view looks along the line to the first.
  for (int robot = 0; robot < world.robotCount(); ++robot) {
    const EnemySpec& e = world.robotSpec(robot);
    robotKeyPoints(world.robotState(robot).position, std::max(e.r1, e.r2) + 0.05,
                   e.armor_height + std::abs(e.dz) + 0.2, keys);
  }

  ChaseCameraPose pose;
  mjv_defaultCamera(&pose.camera);
  pose.camera.type = mjCAMERA_FREE;
  pose.camera.azimuth = std::atan2(along.y(), along.x()) / kDegToRad;
  pose.camera.elevation = kElevationDeg;
  pose.fovy_deg = fovy_deg_;
  // MuJoCo's free camera: forward from azimuth/elevation, up perpendicular in the same
  // vertical plane, eye = lookat - distance * forward.
  const double ca = std::cos(pose.camera.azimuth * kDegToRad),
               sa = std::sin(pose.camera.azimuth * kDegToRad);
  const double ce = std::cos(kElevationDeg * kDegToRad), se = std::sin(kElevationDeg * kDegToRad);
  pose.forward = {ce * ca, ce * sa, se};
  pose.up = {-se * ca, -se * sa, ce};
  const double half_w = 0.5 * size_.width * kFrameFraction,
               half_h = 0.5 * size_.height * kFrameFraction;

  const auto framed = [&](const ChaseCameraPose& p) {
    for (const Eigen::Vector3d& k : keys) {
      cv::Point2d px;
      if (!p.project(k, size_, px) || std::abs(px.x - 0.5 * size_.width) > half_w ||
          std::abs(px.y - 0.5 * size_.height) > half_h)
        return false;
    }
    return true;
  };
  // For each candidate look-at point on the line from our robot to the enemy, pull back
  // from just behind our robot until every key point is well inside the image; keep the
  // closest camera (the tightest frame).
  double best_distance = -1.0;
  Eigen::Vector3d best_lookat = Eigen::Vector3d::Zero();
  for (int f = 0; f < kLookatCandidates; ++f) {
    const double fraction = kLookatFractionMin +
                            (kLookatFractionMax - kLookatFractionMin) * f / (kLookatCandidates - 1);
    const Eigen::Vector2d xy = ours + fraction * separation * along;
    const Eigen::Vector3d lookat(xy.x(), xy.y(), kLookatHeight);
    ChaseCameraPose trial = pose;
    double distance = fraction * separation / ce + 0.5;
    for (int i = 0; i < kMaxPullBackSteps; ++i, distance += kDistanceStep) {
      trial.eye = lookat - distance * pose.forward;
      if (framed(trial)) break;
    }
    if (best_distance < 0.0 || distance < best_distance)
      best_distance = distance, best_lookat = lookat;
  }
  for (int c = 0; c < 3; ++c) pose.camera.lookat[c] = best_lookat[c];
  pose.camera.distance = best_distance;
  pose.eye = best_lookat - best_distance * pose.forward;
  return pose;
}

void ChaseView::decorate(mjvScene& scene, const World& world,
                         const ProjectileField& projectiles) const {
  for (int i = 0; i < scene.nlight; ++i) {
    if (!scene.lights[i].headlight) continue;
    for (int c = 0; c < 3; ++c) {
      scene.lights[i].ambient[c] = kHeadlightAmbient;
      scene.lights[i].diffuse[c] = kHeadlightDiffuse;
    }
  }
  for (int i = 0; i < scene.ngeom; ++i) {
    mjvGeom& g = scene.geoms[i];
    if (g.objtype != mjOBJ_GEOM) continue;
    const auto tint = tint_.find(g.objid);
    if (tint != tint_.end()) std::copy(tint->second, tint->second + 4, g.rgba);
  }
  // Projectiles in flight: a trail of capsules through the recent positions, then the head.
  for (const ProjectileTrack& track : projectiles.tracks()) {
    // A flight's path is nearly straight over the trail (sag ~3 mm), so a few segments
    // through every kTrailStride-th sample do; each geom is a draw call on llvmpipe.
    const int n = static_cast<int>(track.trail.size());
    for (int i = 0; i < n; i += kTrailStride) {
      const int next = i + kTrailStride;
      const Eigen::Vector3d& to = next < n ? track.trail[next] : track.position;
      addSegment(scene, track.trail[i], to, kTrailRadius, kTracerRgba);
    }
    const mjtNum size[3] = {kHeadRadius, kHeadRadius, kHeadRadius};
    addDecoration(scene, mjGEOM_SPHERE, size, track.position.data(), nullptr, kTracerRgba);
  }

  // Hits of the last kFlashSeconds: a bright panel just in front of the plate that was hit.
  // Outcomes are appended in t_end order, so walk back from the newest.
  const double t = world.time();
  const std::vector<ShotOutcome>& outcomes = projectiles.outcomes();
  std::vector<ArmorPlateState> plates;
  for (auto it = outcomes.rbegin(); it != outcomes.rend() && t - it->t_end <= kFlashSeconds + 1e-9;
       ++it) {
    if (!it->hit || it->t_end > t + 1e-9) continue;
    if (plates.empty()) plates = world.armorPlates();
    const auto plate = std::find_if(plates.begin(), plates.end(),
                                    [&](const ArmorPlateState& p) { return p.id == it->plate; });
    if (plate == plates.end()) continue;
    const PlateDimensions d = plateDimensions(plate->type);
    const mjtNum size[3] = {0.003, 0.5 * d.plate_width + 0.01, 0.5 * d.plate_height + 0.01};
    const Eigen::Vector3d center = plate->center + 0.004 * plate->normal;
    mjtNum mat[9];  // row-major, plate frame -> world
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) mat[3 * r + c] = plate->R(r, c);
    addDecoration(scene, mjGEOM_BOX, size, center.data(), mat, kFlashRgba);
  }
}

void ChaseView::render(World& world, const ProjectileField& projectiles,
                       OffscreenRenderer& renderer, cv::Mat& out,
                       const std::function<void(mjvScene&)>& edit) const {
  const ChaseCameraPose p = pose(world);
  renderer.renderView(
      world.mutableData(), p.camera, size_,
      [&](mjvScene& scene) {
        decorate(scene, world, projectiles);
        if (edit) edit(scene);
      },
      out);
}

}  // namespace sim
