#include "sim/plant/projectile_field.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world/robot_mjcf.hpp"

namespace sim {

namespace {

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + u * ab - p).norm();
}

}  // namespace

ProjectileField::ProjectileField(const World& world, double drag_k, const ArmorSensorSpec& sensor,
                                 double max_flight_s)
    : world_(world), drag_k_(drag_k), max_flight_s_(max_flight_s), sensor_(sensor) {
  plate_of_body_.assign(world.model()->nbody, -1);
  for (const ArmorPlateState& p : world.armorPlates())
    if (p.body_id >= 0) plate_of_body_[p.body_id] = p.id;
}

void ProjectileField::launch(double t, const Eigen::Vector3d& position,
                             const Eigen::Vector3d& velocity) {
  Flying f;
  f.state.position = position;
  f.state.velocity = velocity;
  f.outcome.id = next_id_++;
  f.outcome.t_exit = t;
  flying_.push_back(f);
}

Eigen::Vector3d ProjectileField::enemyVelocityAt(const Eigen::Vector3d& p, int robot) const {
  return world_.robotPoseAt(robot, world_.time()).velocityAt(p);
}

bool ProjectileField::traceSegment(Flying& f, double t_end, const Eigen::Vector3d& from,
                                   const Eigen::Vector3d& to,
                                   const std::vector<ArmorPlateState>& plates) {
  for (const ArmorPlateState& p : plates)
    f.outcome.closest_approach =
        std::min(f.outcome.closest_approach, distanceToSegment(p.center, from, to));

  const Eigen::Vector3d seg = to - from;
  const double length = seg.norm();
  if (length <= 0.0) return false;
  const Eigen::Vector3d dir = seg / length;
  // Arena and enemy only: our own robot's geoms never stop our projectiles.
  mjtByte groups[mjNGROUP] = {0};
  groups[mjcf::kArenaGroup] = 1;
  groups[mjcf::kEnemyGroup] = 1;
  int geom = -1;
  const double d =
      mj_ray(world_.model(), world_.data(), from.data(), dir.data(), groups, 1, -1, &geom);
  if (d < 0.0 || d > length) return false;

  const int body = world_.model()->geom_bodyid[geom];
  const int plate = body >= 0 ? plate_of_body_[body] : -1;
  if (plate >= 0) {
    const auto it = std::find_if(plates.begin(), plates.end(),
                                 [&](const ArmorPlateState& p) { return p.id == plate; });
    const double cos_incidence = -dir.dot(it->normal);
    // Only the plate's front face registers a hit (the referee system's sensor is there).
    if (cos_incidence > 0.0) {
      f.outcome.plate = plate;
      f.outcome.robot = it->robot;
      f.outcome.incidence_rad = std::acos(std::min(1.0, cos_incidence));
      // The sensor feels the impact in the plate's own frame: relative velocity.
      const Eigen::Vector3d impact = from + d * dir;
      const Eigen::Vector3d relative = f.state.velocity - enemyVelocityAt(impact, it->robot);
      const ImpactVerdict verdict = sensor_.judge(plate, t_end, relative, it->normal);
      f.outcome.hit = verdict == ImpactVerdict::Hit;
      if (!f.outcome.hit) f.outcome.rejected = verdict;
      const Eigen::Vector3d on_plate = it->R.transpose() * (from + d * dir - it->center);
      f.outcome.impact_on_plate = on_plate.tail<2>();
    }
  }
  return true;
}

std::vector<ProjectileTrack> ProjectileField::tracks() const {
  std::vector<ProjectileTrack> out;
  out.reserve(flying_.size());
  for (const Flying& f : flying_) {
    ProjectileTrack track;
    track.id = f.outcome.id;
    track.position = f.state.position;
    for (int k = f.trail_count; k >= 1; --k)
      track.trail.push_back(f.trail[(f.trail_head - k + kTrailLength) % kTrailLength]);
    out.push_back(std::move(track));
  }
  return out;
}

std::vector<Eigen::Vector3d> ProjectileField::positions() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(flying_.size());
  for (const Flying& f : flying_) out.push_back(f.state.position);
  return out;
}

void ProjectileField::step(double t, double dt, const std::vector<ArmorPlateState>& plates) {
  std::vector<Flying> still;
  for (Flying& f : flying_) {
    const Eigen::Vector3d from = f.state.position;
    if (f.steps++ % kTrailEvery == 0) {
      f.trail[f.trail_head] = from;
      f.trail_head = (f.trail_head + 1) % kTrailLength;
      f.trail_count = std::min(f.trail_count + 1, kTrailLength);
    }
    f.state = stepProjectile(f.state, drag_k_, dt);
    const bool ended = traceSegment(f, t + dt, from, f.state.position, plates) ||
                       f.state.position.z() < 0.0 || t + dt - f.outcome.t_exit > max_flight_s_;
    if (ended) {
      f.outcome.t_end = t + dt;
      outcomes_.push_back(f.outcome);
    } else {
      still.push_back(f);
    }
  }
  flying_.swap(still);
}

}  // namespace sim
